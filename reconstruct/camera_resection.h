#pragma once
// Re-solving one camera's pose (cam_from_world) from known 3D points and its 2D centroids of them,
// intrinsics fixed: the repair of a camera that moved during a take, from the markers the other
// cameras triangulate. Ceres, a robust Huber loss, started from the pose before the move.
//
// A knocked camera turns about its mount, a few centimetres from its optical centre, so the centre
// moves by a fraction of a millimetre: the rotation is solved first with the centre fixed (3
// degrees of freedom), then with the centre free (6); the centre is taken as moved only when that
// lowers the cost by more than chance would (translation_chi2, with the noise estimated from the
// 6-DoF residuals). Over a few hundred markers the free centre trades against the rotation (a
// sideways shift looks like a turn), so a needless 6-DoF fit costs rotation accuracy.
//
// Residual: reconstruct/reprojection_residual.h (R_cw on ceres::EigenQuaternionManifold, C_world
// the camera centre). With the intrinsics re-solved too: reconstruct/intrinsics_resection.h.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"

namespace ceres {
class Problem;
}  // namespace ceres

namespace hamilton {

struct ResectionOptions {
  double huber_px = 1.0;    // scale of the Huber loss, pixels
  int max_iterations = 50;  // Levenberg-Marquardt iterations
  int min_points = 12;      // fewer 2D-3D pairs: no solve
  // The centre counts as moved when freeing it lowers the (whitened) cost by more than this:
  // chi-square with 3 degrees of freedom, 16.3 at p = 0.001. 0: the centre is always free;
  // negative: never.
  double translation_chi2 = 16.3;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct ResectionSummary {
  bool solved = false;  // enough points and Ceres reported a usable solution
  int points = 0;
  bool center_moved = false;  // the 6-DoF solution was taken
  double rms_px = 0.0;        // RMS reprojection error over the points after the solve
};

// The pose of `camera` (its intrinsics; its cam_from_world is the starting point) that best
// projects points_in_world[i] onto pixels[i]. Returns the starting pose when it cannot solve
// (summary->solved false).
Rigid3d ResectCamera(const Camera& camera, const std::vector<Eigen::Vector3d>& points_in_world,
                     const std::vector<Eigen::Vector2d>& pixels,
                     const ResectionOptions& options = {}, ResectionSummary* summary = nullptr);

// Runs Ceres on a re-solve's problem as every re-solve does (dense QR, at most max_iterations,
// silent, one thread); Ceres' final cost (half the sum of the robustified squared residuals) when
// it reports a usable solution, else nullopt.
std::optional<double> SolveResectionProblem(ceres::Problem* problem, int max_iterations);

// RMS reprojection error (pixels, per point) of points_in_world[i] against pixels[i] through
// `camera` (points behind it left out; none: 0).
double ReprojectionRmsPx(const Camera& camera, const std::vector<Eigen::Vector3d>& points_in_world,
                         const std::vector<Eigen::Vector2d>& pixels);

}  // namespace hamilton
