#pragma once
// Correspondence across views in one frame, without any prior: which centroids of which cameras
// are images of the same marker. Every pair of centroids of two cameras whose viewing rays pass
// close to each other (the epipolar constraint, measured as pixels at the point's depth) seeds a
// candidate; the candidate is triangulated, verified by reprojection into every other camera (the
// centroids near its projection join it), refined, and stripped of views that disagree. Candidates
// are then taken greedily, most views and lowest residual first, so that each centroid serves at
// most one marker. Ghosts (chance ray crossings) rarely gather a third view, and merged centroids
// lose their view to the marker that explains them best.

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/rig.h"
#include "reconstruct/rig_geometry.h"
#include "reconstruct/triangulation.h"
#include "reconstruct/undistort.h"

namespace hamilton {

struct CorrespondenceOptions {
  // Epipolar gate: distance between two viewing rays at their closest approach, converted to pixels
  // at the point's depth (focal length / depth).
  double pair_max_px = 2.0;
  // A camera's centroid joins a candidate when it lies within this of the candidate's projection.
  double support_radius_px = 2.5;
  // After refinement, views whose reprojection error exceeds this are dropped (worst first).
  double max_view_residual_px = 1.0;
  // Accepted points: RMS reprojection error at most this (pixels).
  double max_rms_px = 0.8;
  // Points seen by exactly two cameras have no independent check: a tighter RMS bound (pixels).
  double two_view_max_rms_px = 0.6;
  int min_views = 2;  // at least 2
  // A seed that gathers the views an earlier seed of the frame gathered gets that verdict again
  // instead of a second triangulation (an evaluation is a function of the gathered views). False:
  // every gathering is evaluated (the matcher before; the same points, tested).
  bool reuse_evaluations = true;
  TriangulationOptions triangulation;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// A marker found in one frame.
struct FramePoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // metres, world frame
  double rms_px = 0.0;                                 // RMS reprojection error, pixels
  double rms_ray_distance_m = 0.0;                     // RMS distance to its rays, metres
  std::vector<std::pair<int, int>> views;              // (rig camera, centroid index), by camera
  int num_views() const { return static_cast<int>(views.size()); }
};

// The markers of one frame. Each centroid of `frame` is used by at most one returned point.
std::vector<FramePoint> FindCorrespondences(const Rig& rig, const FrameViews& frame,
                                            const CorrespondenceOptions& options = {});
// The same with the rig's geometry computed once for many frames (ComputeRigGeometry(rig)).
std::vector<FramePoint> FindCorrespondences(const Rig& rig, const RigGeometry& geometry,
                                            const FrameViews& frame,
                                            const CorrespondenceOptions& options = {});

// The full matcher with its buffers kept from call to call (one per thread): Find gives exactly
// what FindCorrespondences gives, without allocating them again for every frame.
class FullMatcher {
 public:
  FullMatcher();
  ~FullMatcher();
  FullMatcher(FullMatcher&&) noexcept;
  FullMatcher& operator=(FullMatcher&&) noexcept;
  std::vector<FramePoint> Find(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
                               const CorrespondenceOptions& options = {});
  struct Buffers;  // defined in correspondence.cpp

 private:
  std::unique_ptr<Buffers> buffers_;
};

// The verification of one candidate, as FindCorrespondences does it: triangulates `views`
// ((camera, centroid) of `frame`, sorted by camera), dropping the view of the largest residual
// while it exceeds max_view_residual_px; true when at least min_views remain within the RMS bound
// (two_view_max_rms_px for two views). *point: the last triangulation; *buffer: scratch. `start`:
// where the triangulations' refinement starts (a prediction of the point), else from the linear
// estimate (Triangulate).
bool VerifyViews(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
                 const CorrespondenceOptions& options, std::vector<std::pair<int, int>>* views,
                 std::vector<PointView>* buffer, TriangulatedPoint* point,
                 const Eigen::Vector3d* start = nullptr);

}  // namespace hamilton
