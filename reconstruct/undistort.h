#pragma once
// Undistortion of one frame's centroids: from distorted pixels to normalised image coordinates and
// unit viewing rays in the world frame. Computed once per camera and frame, then shared by the
// epipolar search, the triangulation and the verification.

#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/centroids.h"
#include "core/rig.h"
#include "reconstruct/undistort_table.h"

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

// The undistortion of a whole take: each camera's table of the inverse distortion
// (reconstruct/undistort_table.h) and its world_from_cam rotation, computed once for many frames.
// Results agree with UndistortFrame to ~1e-12 px (NaN where UndistortFrame gives NaN).
class RigUndistorter {
 public:
  explicit RigUndistorter(const Rig& rig, const UndistortTableOptions& options = {});
  // As UndistortFrame(rig, centroids), into *frame: its buffers are reused, so a frame of no more
  // centroids than an earlier one allocates nothing.
  void Undistort(const std::vector<const std::vector<Centroid>*>& centroids,
                 FrameViews* frame) const;

 private:
  std::vector<UndistortTable> tables_;
  std::vector<Eigen::Matrix3d> world_from_cam_;
};

}  // namespace hamilton
