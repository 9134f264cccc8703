#pragma once
// A segment that comes back with none of its markers labelled (a foot after seconds behind the
// other leg), labelled as a group from its joint (docs/model_labelling.md). While a segment is
// hidden the IK holds it where it was relative to its parent, so its markers' predictions drift
// centimetres from the returning points (reconstruct/model_labelling.h's gate); but the segment's
// joint centre is where its parent's solved pose puts it, and only the segment's rotation about
// that joint is unknown. So, for a stretch of frames in which none of the segment's labels is
// measured:
//   1. the candidates: unlabelled tracks seen within reach of the joint centre (the segment's
//      largest marker offset plus reach_margin_m), free over their frames for the segment's labels;
//   2. in the frame of the stretch where most candidates are seen, every assignment of
//      min(candidates, markers) of them to distinct markers of the segment (few: enumerated) is
//      fitted by the rotation about the joint centre (core/rigid_fit.h, the joint weighted so that
//      it stays put) and scored by the RMS distance of the assigned points to j + R * offset;
//      when none fits within the bound, assignments of one candidate fewer are tried (down to
//      min_markers: a candidate that is a ghost or a neighbour's marker is left out);
//      assignments whose rotation turns more than max_turn_deg from the expected one are left out:
//      the segment's rotation relative to its parent in the last frame before the stretch, carried
//      by the parent's pose (a head's near-rectangle of markers fits turned by 180 degrees too; no
//      joint turns that far in the seconds of an occlusion; the IK's own held rotation is no
//      guide: on the walks tested it drifts by up to 135 degrees while the markers are absent);
//   3. the best assignment is taken when its RMS is within the bound (rms_factor times the IK's
//      marker residual on the take, which holds both the noise and the offsets' calibration
//      spread, at least min_bound_m and at most max_bound_m) and its confidence
//      1 - d_best / d_next is at least min_confidence; its tracks are moved into their labels'
//      columns, each with a labels.csv record flagged `model_labelled`.
// Unverified labelled stretches (labels.csv) count as unlabelled tracks (unverified_as_unlabelled).
// The segment's other markers follow from the next round's predictions (the labelled markers pin
// the segment's pose); the gaps are filled afterwards as usual.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/io/labels_csv.h"
#include "core/rigid3.h"
#include "core/trajectories.h"

namespace hamilton {

// One segment of a solved skeleton, as app/ hands it over (reconstruct must not include solve).
struct SegmentModel {
  std::string name;
  std::vector<int> columns;              // its markers' columns in the labelled trajectories
  std::vector<Eigen::Vector3d> offsets;  // their offsets in the segment's frame, from its joint
  // world_from_segment in every frame of the take (nullopt: not solved): its translation is the
  // joint centre (where the parent puts it), its rotation the one the IK found or held.
  std::vector<std::optional<Rigid3d>> world_from_segment;
  // The parent segment's world_from_segment in every frame; empty for the root.
  std::vector<std::optional<Rigid3d>> world_from_parent;
};

struct SegmentReturnOptions {
  double reach_margin_m = 0.05;  // a candidate is within the largest offset plus this of the joint
  double rms_factor = 4.0;       // the bound: this times the IK's marker residual ...
  double min_bound_m = 0.004;    // ... but at least this ...
  double max_bound_m = 0.015;    // ... and at most this (metres)
  double min_confidence = 0.5;   // 1 - d_best / d_next
  double max_turn_deg = 90.0;    // fitted rotation against the expected one
  int min_markers = 2;           // assigned markers at least (the rotation needs two)
  int min_track_frames = 3;      // shorter tracks are no candidates (ghosts are short)
  int max_candidates = 6;        // the nearest to the joint are enumerated, at most this many
  // Labelled stretches flagged `unverified` count as unlabelled tracks: a segment whose measured
  // samples are all unsure is hidden, and its unsure stretches are candidates (those no segment
  // takes keep their label and record).
  bool unverified_as_unlabelled = true;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct SegmentReturnSummary {
  int stretches = 0;        // stretches of a segment with no label measured and a candidate seen
  int assigned = 0;         // of them, assigned as a group
  int tracks_labelled = 0;  // unlabelled tracks that took a label
  long samples = 0;         // their samples
  int outside_bound = 0;    // best assignment's RMS beyond the bound
  int ambiguous = 0;        // within the bound, below min_confidence
};

// `markers` holds the labelled columns (measured samples only), `unlabelled` the unlabelled
// tracks (one per column, markers' frames), `labels` the labels.csv records of `markers`;
// `marker_rms_m` the IK's marker residual on the take. On return the assigned tracks are in their
// labels' columns (and out of `unlabelled`, whose emptied columns are dropped), with their records
// in `labels` (sorted as reconstruct/model_labelling.h sorts them). Throws std::invalid_argument
// for invalid options or segments whose columns, offsets or frames disagree with `markers`.
SegmentReturnSummary AssignReturningSegments(const std::vector<SegmentModel>& segments,
                                             double marker_rms_m,
                                             const SegmentReturnOptions& options,
                                             MarkerTrajectories* markers,
                                             MarkerTrajectories* unlabelled,
                                             std::vector<LabelRecord>* labels);

}  // namespace hamilton
