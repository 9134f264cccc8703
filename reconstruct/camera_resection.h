#pragma once
// Re-solving one camera's pose (cam_from_world) from known 3D points and its 2D centroids of them,
// intrinsics fixed: the repair of a camera that moved during a take, from the markers the other
// cameras triangulate. Ceres, 6 degrees of freedom (a knock may shift a camera as well as turn
// it), a robust Huber loss, started from the pose before the move.
//
// Residual (pixels), per point X_world and centroid u (distorted, pixel-centre convention):
//   r = ProjectPointInCamera(intrinsics, R_cw X_world + t_cw) - u,
// with R_cw on ceres::EigenQuaternionManifold.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"

namespace hamilton {

struct ResectionOptions {
  double huber_px = 1.0;    // scale of the Huber loss, pixels
  int max_iterations = 50;  // Levenberg-Marquardt iterations
  int min_points = 12;      // fewer 2D-3D pairs: no solve
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct ResectionSummary {
  bool solved = false;  // enough points and Ceres reported a usable solution
  int points = 0;
  double rms_px = 0.0;  // RMS reprojection error over the points after the solve
};

// The pose of `camera` (its intrinsics; its cam_from_world is the starting point) that best
// projects points_in_world[i] onto pixels[i]. Returns the starting pose when it cannot solve
// (summary->solved false).
Rigid3d ResectCamera(const Camera& camera, const std::vector<Eigen::Vector3d>& points_in_world,
                     const std::vector<Eigen::Vector2d>& pixels,
                     const ResectionOptions& options = {}, ResectionSummary* summary = nullptr);

}  // namespace hamilton
