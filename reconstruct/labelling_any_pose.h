#pragma once
// Labelling of one frame's unlabelled points in any pose (no T-pose) with the subject's skeleton:
// only its segments, joint offsets and marker offsets (skeleton.toml), never a template pose.
//
// 1. Segments with three or more markers: pose hypotheses from rigid constellation matching
//    (reconstruct/segment_matching.h).
// 2. One hypothesis (or none) per such segment, chosen jointly by a bounded depth-first search over
//    the segments in tree order: each point serves one marker; a segment's joint centre, as its own
//    hypothesis puts it, must lie within joint_gate_m of where its parent's hypothesis puts it, or,
//    through segments without a pose, within their summed bone lengths (plus reach_slack_m). The
//    most markers explained wins (less a small penalty for turning far from the ancestor), counting
//    as support the markers of 1- and 2-marker neighbours found at their exact distance from the
//    joint the hypothesis shares with them; this is what tells a left forearm from the mirror image
//    of the right one.
// 3. Markers of segments without a pose (1- and 2-marker segments, occluded constellations) from
//    the kinematic chain: distances to the joint centres of posed neighbours and to the labelled
//    markers of their own segment, one unambiguous match at a time.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"
#include "core/skeleton.h"
#include "reconstruct/segment_matching.h"

namespace hamilton {

struct AnyPoseOptions {
  SegmentMatchOptions segment;
  // A joint centre as the child's hypothesis and as its parent's put it: within this (metres).
  double joint_gate_m = 0.03;
  // Joints linked through segments without a pose: within their summed bone lengths plus this.
  double reach_slack_m = 0.05;
  // A hypothesis turned by the angle a from its nearest posed ancestor (relative to the rest
  // pose) is worth rotation_penalty x a / pi markers less: what tells a head facing forwards
  // from one facing backwards (their markers form a near rectangle) and an upright pelvis from
  // an upside-down one when the children do not decide.
  double rotation_penalty = 0.3;
  // Chain matching: a point's distance to a known joint centre or to a labelled marker of the same
  // segment may differ from the skeleton's by this (metres).
  double chain_tolerance_m = 0.01;
  // A joint centre reached through one more segment without a pose (taken at rest relative to its
  // parent) is known to this share of that segment's bone length, added to the tolerance.
  double chain_rest_share = 0.35;
  // A chain match must beat every alternative (another point for the marker, another marker for
  // the point) by this, in tolerances (RMS over the constraints), or it is left out.
  double chain_margin = 0.5;
  long max_search_nodes = 200000;  // bound on the search of step 2
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct AnyPoseFit {
  std::vector<int> point_of_marker;  // per skeleton marker: index into the points, or -1
  std::vector<std::optional<Rigid3d>> world_from_segment;  // segments posed by their markers
  // Where each marker is in the frame: its point, else where its posed segment puts it; anchored
  // is 0 when neither is known.
  std::vector<Eigen::Vector3d> anchor;
  std::vector<char> anchored;
  int matched = 0;         // markers with a point
  int chain_matched = 0;   // of them, found by step 3
  int posed_segments = 0;  // segments posed in step 2
  double rms_m = 0.0;      // RMS distance of the posed segments' markers to their points
  long search_nodes = 0;
};

// Labels `points` (one frame, world frame, metres) with skeleton's markers. Points that fit no
// marker (ghosts, other subjects) stay unmatched. Throws std::invalid_argument for unusable
// options.
AnyPoseFit FitAnyPose(const Skeleton& skeleton, const std::vector<Eigen::Vector3d>& points,
                      const AnyPoseOptions& options = {});

// Step 3 alone, in a frame whose points are partly labelled (*point_of_marker: per skeleton marker
// its point, or -1): segments with three or more labelled markers are posed by them (Kabsch); then
// the unlabelled markers flagged in `wanted` (one flag per skeleton marker) are matched among the
// points no marker holds, each one only when no other unlabelled marker competes for its point.
// Returns how many it labelled.
int LabelByChain(const Skeleton& skeleton, const std::vector<Eigen::Vector3d>& points,
                 const std::vector<char>& wanted, const AnyPoseOptions& options,
                 std::vector<int>* point_of_marker);

}  // namespace hamilton
