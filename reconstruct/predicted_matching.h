#pragma once
// Prediction-driven correspondence, frame after frame of a stretch of a take: the markers found in
// the previous frames predict their position in this one (constant velocity); each prediction is
// projected into every camera and takes the one centroid within a gate there; the views are
// triangulated and verified with the full matcher's own gates (reconstruct/correspondence.h:
// residual per view, RMS bounds), and kept only when the refined point's projection finds exactly
// these centroids as the nearest within the support radius, and none in the other cameras. Whatever
// is ambiguous (two centroids within a prediction's gate, two predictions on one centroid),
// unverified or unpredicted (new markers, returns after occlusion) goes through the full matcher
// (FindCorrespondences) on the centroids that no prediction kept. Ghosts are then dropped
// (reconstruct/ghost_filter.h) over the frame's points, and the points left predict the next frame.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rig.h"
#include "reconstruct/correspondence.h"
#include "reconstruct/ghost_filter.h"
#include "reconstruct/pixel_index.h"
#include "reconstruct/rig_geometry.h"
#include "reconstruct/undistort.h"

namespace hamilton {

struct PredictedMatchingOptions {
  bool enabled = true;  // false: the full matcher on every frame
  // A prediction's projection takes the centroid within this radius (pixels); two centroids within
  // it make the prediction ambiguous. Covers the prediction's error (centroid noise and
  // acceleration: well under a pixel at 240 Hz) with room; a prediction farther off finds nothing
  // and is left to the full matcher.
  double gate_px = 2.0;
  // Views a predicted point needs (at least 3: two-view points have no independent check and are
  // left to the full matcher, which weighs them against every other candidate).
  int min_views = 3;
  // A point the full matcher found continues the previous frame's nearest unmatched point within
  // this distance (metres per frame: 6 m/s at 240 Hz), which gives it a velocity.
  double max_step_m = 0.025;
  // Frames matched in sequence from a fresh start (the first frame of a stretch has no prediction):
  // stretches are independent, so threads share the take without changing its result. A fresh
  // start costs its first two frames the full matcher (300 to 500 us each on `small`): 4 s at
  // 240 Hz keeps that at about 1 us a frame and still gives a minute 15 stretches to share.
  int stretch_frames = 960;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct PredictedMatchingSummary {
  long predicted_points = 0;  // points kept from a prediction
  long full_points = 0;       // points the full matcher found among the leftovers
  long ambiguous = 0;         // predictions left to the full matcher as ambiguous
  long unverified = 0;        // predictions whose views failed the gates or changed on refinement
  void Add(const PredictedMatchingSummary& other);
};

// The matcher of one stretch of frames, given in order. Holds the previous frame's points and
// reusable buffers; one per thread.
class PredictedMatcher {
 public:
  PredictedMatcher(const CorrespondenceOptions& correspondence, const GhostFilterOptions& ghosts,
                   const PredictedMatchingOptions& options);
  // The points of the next frame (each centroid used by at most one), ghosts dropped (*ghosts:
  // how many), with `rig` valid in this frame and `geometry` = ComputeRigGeometry(rig).
  std::vector<FramePoint> Next(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
                               int* ghosts);
  const PredictedMatchingSummary& summary() const { return summary_; }

 private:
  // A point of the previous frame: where it predicts itself next.
  struct Marker {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // metres per frame
    bool has_velocity = false;
  };
  // A prediction's views: one (camera, centroid) per camera that has one in the gate.
  struct Prediction {
    int marker = -1;
    std::vector<std::pair<int, int>> views;
    bool rejected = false;
    // Per camera: the prediction's pixel and what lies around it (the nearest within gate_px, the
    // clearances within gate_px + support_radius_px; zero where it projects behind the camera).
    std::vector<Eigen::Vector2d> pixels;
    std::vector<PixelIndex::Neighbourhood> around;
  };
  void Predict(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame);
  // Triangulates and verifies the prediction; fills *point when it is kept.
  bool Verify(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
              Prediction* prediction, FramePoint* point);
  // The point's pixel in camera c; false when it lies closer than min_depth_m in front of it.
  bool Project(const Rig& rig, const RigGeometry& geometry, int c, const Eigen::Vector3d& point,
               Eigen::Vector2d* pixel) const;
  // The nearest centroid of camera c within the support radius of the refined point's `pixel`:
  // `expected` (-1: none) when the prediction's clearances there prove it without a search (the
  // pixel moved from the prediction's by less than they leave), else from the index.
  int NearestAtRefined(const Prediction& prediction, const FrameViews& frame, int c,
                       const Eigen::Vector2d& pixel, int expected) const;
  // The full matcher on the centroids no kept prediction uses; appends its points.
  void MatchLeftovers(const Rig& rig, const RigGeometry& geometry, const FrameViews& frame,
                      std::vector<FramePoint>* points);
  // The frame's points (after the ghost filter) become the markers that predict the next frame.
  void Remember(const std::vector<FramePoint>& points);

  CorrespondenceOptions correspondence_;
  GhostFilterOptions ghosts_;
  PredictedMatchingOptions options_;
  PredictedMatchingSummary summary_;
  std::vector<Marker> markers_;
  // Buffers reused from frame to frame.
  std::vector<PixelIndex> index_;        // per camera
  std::vector<std::vector<int>> owner_;  // [camera][centroid]: prediction, -1, -2 (two)
  std::vector<Prediction> predictions_;
  std::vector<PointView> point_views_;
  TriangulatedPoint triangulated_;                // Verify's
  std::vector<int> kept_;                         // Next's: the prediction of each kept point
  std::vector<char> drop_;                        // Next's: kept points that share a centroid
  std::vector<Marker> next_markers_;              // Remember's
  std::vector<char> continued_;                   // Remember's: previous markers continued
  std::vector<int> unlinked_;                     // Remember's: points no prediction continued
  std::vector<std::vector<int>> leftover_index_;  // [camera][leftover centroid]: its index
  FrameViews leftovers_;
  FullMatcher full_matcher_;  // the leftovers' matcher, its buffers kept
};

}  // namespace hamilton
