#pragma once
// Labelling from the solved skeleton in a session (`hamilton run`, after solve; docs/
// model_labelling.md). It spans two stages, so it lives with the program, as a library tests
// call: solve/ predicts, reconstruct/ labels.
//   1. results/markers.c3d's measured samples (its fills taken out) solved with the subject's
//      skeleton.toml (every subject's skeleton file with [[subject]] tables, each on its own
//      columns), and every marker's position in every frame predicted by the forward kinematics of
//      the solved pose (solve/model_fill.h: a marker is absent from the frames it is missing in,
//      so the pose there comes from the other markers);
//   2. the unlabelled tracks (results/unlabelled.c3d) and the labelled stretches below the
//      confidence threshold or unverified (results/labels.csv) labelled against those predictions
//      (reconstruct/model_labelling.h);
//      1 and 2 again, up to max_rounds, while stretches take labels: a segment's first returning
//      markers labelled pin its pose, so that the others' predictions are closer the next time;
//      before the first labelling, pairs of labels that came back together and misfit the
//      predictions are exchanged when the IK of the exchanged take fits them clearly better
//      (reconstruct/model_swap_check.h: a swap the rigidity test cannot see); before each
//      labelling, a segment with none of its labels measured (or only unverified ones) over a
//      stretch takes the unlabelled tracks near its joint as a group
//      (reconstruct/segment_return.h);
//   3. the gaps filled again with the session's [fill] steps but `model` (which `hamilton run`
//      runs after this, app/session_fill.h), and results/markers.c3d, markers.trc, fills.csv,
//      labels.csv, unlabelled.c3d and reconstruction.toml's fill figures rewritten (atomically).
// When a stretch took a label, the caller solves the take again.

#include <filesystem>
#include <string>

#include "reconstruct/gap_fill.h"
#include "reconstruct/model_labelling.h"
#include "reconstruct/model_swap_check.h"
#include "reconstruct/segment_return.h"
#include "solve/solve_take.h"

namespace hamilton {

struct SessionRelabelOptions {
  ModelLabellingOptions labelling;
  ModelSwapOptions swaps;
  SegmentReturnOptions segments;
  bool group_segments = true;  // the group assignment of returning segments
  int max_rounds = 3;          // solve-and-label rounds at most (each one IK of the take)
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct SessionRelabelSummary {
  // Every subject's and round's labels added up; candidates of the first round, outside_gate and
  // ambiguous of the last.
  ModelLabellingSummary labelling;
  int rounds = 0;
  int swap_hypotheses = 0;      // exchanges tested (one IK each)
  int swaps_repaired = 0;       // exchanges kept
  int subjects = 0;             // skeletons that predicted
  int solved_frames = 0;        // frames the IK solved (the first subject's, last round)
  double marker_rmse_mm = 0.0;  // its marker residual
  // Every round's group assignments added up; stretches of the first round, outside_bound and
  // ambiguous of the last.
  SegmentReturnSummary segments;
  GapFillSummary gap_fill;  // the gaps filled again
  bool Changed() const {
    return labelling.labelled + labelling.relabelled + swaps_repaired + segments.tracks_labelled >
           0;
  }
};

// The steps above on the session `dir`; `fill` is SessionGapFillOptions's. InputError naming the
// file for a session without a skeleton file, without results/markers.c3d, or whose
// unlabelled.c3d does not have the markers' frames.
SessionRelabelSummary RelabelSessionFromModel(const std::filesystem::path& dir,
                                              const GapFillOptions& fill,
                                              const SessionRelabelOptions& options = {},
                                              const SolveProgress& progress = {});

}  // namespace hamilton
