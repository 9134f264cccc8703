#pragma once
// Leave-one-out reprojection residuals of one frame: every marker found by the correspondence is
// triangulated again from the views of all cameras but c, projected into camera c, and compared
// with camera c's centroid of it (its own view when it has one, else the nearest unambiguous
// centroid within a search radius: a camera that moved lost its views to the correspondence's
// residual gate). A camera whose pose is right shows zero-mean residuals at its noise floor; a
// camera that moved shows a shift. The bumped-camera check (reconstruct/bump_check.h) watches
// these over the take and re-solves moved cameras from them.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/centroids.h"
#include "core/rig.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/pixel_index.h"
#include "reconstruct/triangulation.h"

namespace hamilton {

struct LeaveOneOutOptions {
  // A camera's centroid is taken for a point it has no view of when it lies within this of the
  // point's projection (pixels): the largest movement of the image that can be found.
  double search_radius_px = 8.0;
  // ... and the second nearest centroid lies at least this many times farther away.
  double ambiguity_ratio = 2.0;
  // True: a point with a view of camera c is triangulated again without it (the exact leave-one-
  // out residual). False: the point as found is used, c's view included, which shrinks c's
  // residual by about 1 / (number of views) and costs a projection instead of a triangulation:
  // cheap enough to watch a whole take, and a step shrinks alike.
  bool retriangulate = true;
  TriangulationOptions triangulation;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// A marker seen by camera c and triangulated by the other cameras.
struct LeaveOneOutSample {
  int frame = 0;
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();  // from the other cameras, metres
  Eigen::Vector2d observed_px = Eigen::Vector2d::Zero();     // camera c's centroid (distorted)
  Eigen::Vector2d residual_px = Eigen::Vector2d::Zero();     // observed - projected, pixels
};

// The centroid of `pixels` nearest to `projected` within `radius_px` whose runner-up lies
// `ambiguity_ratio` times farther, or -1.
int UnambiguousNearest(const std::vector<Centroid>& pixels, const Eigen::Vector2d& projected,
                       double radius_px, double ambiguity_ratio);

// What LeaveOneOutResiduals keeps from call to call (one per thread): each camera's centroid
// index, through which the search for a centroid near a projection skips the scan of all the
// camera's centroids where none lies within the search radius (most points a camera has no view
// of are hidden from it), and the cameras' rotations as matrices (the projections' rotation: the
// residuals are Camera::Project's to ~1e-12 px).
struct LeaveOneOutBuffers {
  std::vector<std::vector<Eigen::Vector2d>> pixels;  // per camera, the centroids' pixels
  std::vector<PixelIndex> indexes;                   // per camera, over `pixels`
  std::vector<char> indexed;                         // per camera: built for this call
  std::vector<Eigen::Matrix3d> rotations;            // per camera, cam_from_world's
};

// samples[c] lists camera c's samples of `frame`. centroids[c] is camera c's centroid list of the
// frame (the one `points` index into); points come from FindCorrespondences with `rig`.
// only_camera >= 0: that camera's samples alone (the others' lists stay empty).
std::vector<std::vector<LeaveOneOutSample>> LeaveOneOutResiduals(
    const Rig& rig, int frame, const std::vector<const std::vector<Centroid>*>& centroids,
    const std::vector<FramePoint>& points, const LeaveOneOutOptions& options = {},
    int only_camera = -1);
// The same into *samples (its vectors reused), with the buffers of earlier calls.
void LeaveOneOutResiduals(const Rig& rig, int frame,
                          const std::vector<const std::vector<Centroid>*>& centroids,
                          const std::vector<FramePoint>& points, const LeaveOneOutOptions& options,
                          int only_camera, LeaveOneOutBuffers* buffers,
                          std::vector<std::vector<LeaveOneOutSample>>* samples);

}  // namespace hamilton
