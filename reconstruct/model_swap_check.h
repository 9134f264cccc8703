#pragma once
// Two labels exchanged where the rigidity test cannot see it (reconstruct/swap_repair.h: two
// markers of a segment with no third seen, such as the wrist markers of a forearm coming back
// without its forearm marker), found with the solved skeleton (docs/model_labelling.md). The IK
// of a take fits exchanged markers only by twisting their segment against its neighbours, so the
// two keep a residual well above the noise. Each pair of labels whose runs of samples came back
// together (began within max_start_offset_frames of each other, both after a gap) and both misfit
// their predictions by more than suspect_rms_m is a hypothesis: the caller exchanges the two
// columns over the runs' common frames, solves again, and keeps the exchange when the pair's RMS
// distance to the new predictions falls below `improvement` times the old (solve/ predicts,
// app/session_relabel.cpp decides; reconstruct must not include solve).

#include <string>
#include <vector>

#include "core/io/labels_csv.h"
#include "core/trajectories.h"
#include "reconstruct/swap_repair.h"

namespace hamilton {

struct ModelSwapOptions {
  // A run whose RMS distance to its own prediction exceeds this is suspect (metres; the IK's
  // residual of a right label is the noise and the skin's motion: about 1 mm on synthetic takes).
  double suspect_rms_m = 0.003;
  double improvement = 0.5;          // the exchange must bring the pair's RMS below this share
  int max_start_offset_frames = 12;  // the two runs began within this many frames
  int min_frames = 10;               // common frames needed
  int max_hypotheses = 8;            // exchanges tested at most (one IK of the take each)
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct SwapHypothesis {
  SwapRepair exchange;  // columns and their common frames
  double rms_m = 0.0;   // the pair's RMS distance to the predictions as labelled now
};

// The hypotheses, most misfitting first, at most max_hypotheses; a column takes part in one.
// `predictions` has the markers' labels and frames. Throws std::invalid_argument for invalid
// options or predictions that do not fit the markers.
std::vector<SwapHypothesis> FindSwapHypotheses(const MarkerTrajectories& markers,
                                               const MarkerTrajectories& predictions,
                                               const ModelSwapOptions& options = {});

// The RMS distance of the exchange's two columns to their predictions over its frames (the
// samples present in both), metres; infinity when none is.
double PairRms(const MarkerTrajectories& markers, const MarkerTrajectories& predictions,
               const SwapRepair& exchange);

// labels.csv after exchanges of `labels` (the markers' column labels): a record of either label
// overlapping an exchange is split at its ends; the part inside takes the other label and the
// flags swap_repaired and model_labelled.
void ApplyExchangesToRecords(const std::vector<SwapRepair>& exchanges,
                             const std::vector<std::string>& labels,
                             std::vector<LabelRecord>* records);

}  // namespace hamilton
