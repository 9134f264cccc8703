#pragma once
// The pose of one rigid segment from one frame's unlabelled points. The segment's markers (their
// offsets in the segment frame, from skeleton.toml) form a rigid constellation: every triple of
// points whose pairwise distances match those of a triple of the markers within a tolerance gives
// a hypothesis (the Kabsch fit of the triple), verified by the segment's remaining markers (each
// takes the nearest free point within a gate of where the hypothesis puts it) and refitted to all
// its matches. Distances cannot tell a constellation from its mirror image (a left limb from a
// right one): that is left to the kinematic chain (reconstruct/labelling_any_pose.h).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"

namespace hamilton {

struct SegmentMatchOptions {
  // A point pair matches a marker pair when their distances differ by at most this (metres): the
  // reconstruction noise (< 1 mm) plus the calibrated offsets' error.
  double distance_tolerance_m = 0.008;
  // A marker matches a point within this of where the hypothesis puts it (metres).
  double gate_m = 0.012;
  int max_hypotheses = 12;  // the best kept per segment
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct SegmentHypothesis {
  Rigid3d world_from_segment;
  std::vector<int> point_of_marker;  // per marker of the constellation: index into points, or -1
  int matched = 0;                   // markers with a point (at least 3)
  double rms_m = 0.0;                // RMS distance of the matched markers to their points
};

// Hypotheses for a segment whose markers sit at markers_in_segment (segment frame, metres; at
// least three) among `points` (world frame, metres), best first: most markers matched, then lowest
// RMS. Hypotheses with the same matches appear once. Empty when no triple fits. Throws
// std::invalid_argument for fewer than three markers or unusable options.
std::vector<SegmentHypothesis> MatchSegment(const std::vector<Eigen::Vector3d>& markers_in_segment,
                                            const std::vector<Eigen::Vector3d>& points,
                                            const SegmentMatchOptions& options = {});

}  // namespace hamilton
