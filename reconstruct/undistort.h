#pragma once
// Undistortion of one frame's centroids: from distorted pixels to normalised image coordinates and
// unit viewing rays in the world frame. Computed once per camera and frame, then shared by the
// epipolar search, the triangulation and the verification.

#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/centroids.h"
#include "core/rig.h"

namespace hamilton {

// The centroids of one camera in one frame, in the order of the capture file.
struct ViewCentroids {
  std::vector<Eigen::Vector2d> pixels;         // distorted image, pixel-centre convention
  std::vector<Eigen::Vector2d> normalized;     // undistorted (x/z, y/z) in the camera frame
  std::vector<Eigen::Vector3d> rays_in_world;  // unit viewing directions, world frame
  int size() const { return static_cast<int>(pixels.size()); }
};

// All cameras of one frame; views[c] belongs to rig camera c.
struct FrameViews {
  std::vector<ViewCentroids> views;
};

// Undistorts the centroids of one camera. Centroids whose undistortion does not converge to a
// finite value are kept with NaN rays (they match nothing downstream).
ViewCentroids UndistortCentroids(const Camera& camera, const std::vector<Centroid>& centroids);

// Undistorts one frame: centroids[c] lists the centroids of rig camera c (nullptr: none).
FrameViews UndistortFrame(const Rig& rig,
                          const std::vector<const std::vector<Centroid>*>& centroids);

}  // namespace hamilton
