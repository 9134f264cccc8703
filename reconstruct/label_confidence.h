#pragma once
// A confidence for every labelled stretch of a trajectory (results/labels.csv). A stretch is a run
// of frames that one decision labelled: a track that took the label (reconstruct/labelling.h),
// split where the swap detector (reconstruct/swap_repair.h) exchanged labels.
//
// Confidence of a stretch with label l, from the rigidity mismatch of reconstruct/label_fit.h over
// the stretch's valid samples p_f:
//   e_l = RMS over f of mismatch(l, p_f)                       (the label's own fit)
//   e_k = RMS over f of mismatch(k, p_f), for every other label k with a segment mate seen
//   confidence = clamp(1 - e_l / min_k e_k, 0, 1)
// so 1 is a perfect fit where every other label misfits, 0 a label that fits no better than the
// next best. Without a segment mate seen with the stretch (or with any alternative), nothing
// measures the fit: confidence 0 and the flag `unverified`.

#include <vector>

#include "core/io/labels_csv.h"
#include "core/skeleton.h"
#include "core/trajectories.h"
#include "reconstruct/swap_repair.h"

namespace hamilton {

struct LabelStretch {
  int label = 0;  // column of the trajectories = index into skeleton.markers
  int first_frame = 0;
  int last_frame = 0;  // inclusive
  bool swap_repaired = false;
};

// The stretches after the repairs (in their order): every stretch of label a or b that overlaps a
// repair is split at its ends, and the part inside takes the other label and the swap_repaired
// mark.
std::vector<LabelStretch> ApplyRepairsToStretches(std::vector<LabelStretch> stretches,
                                                  const std::vector<SwapRepair>& repairs);

// One labels.csv record per stretch that holds a valid sample, its frames trimmed to its first and
// last valid samples, sorted by marker column and first frame.
std::vector<LabelRecord> LabelConfidences(const Skeleton& skeleton,
                                          const MarkerTrajectories& trajectories,
                                          const std::vector<LabelStretch>& stretches);

// RepairSwaps on `trajectories`, then the stretches after the repairs, then their records;
// *repairs (when given) receives the repairs.
std::vector<LabelRecord> RepairSwapsAndRateLabels(const Skeleton& skeleton,
                                                  const SwapRepairOptions& options,
                                                  const std::vector<LabelStretch>& stretches,
                                                  MarkerTrajectories* trajectories,
                                                  std::vector<SwapRepair>* repairs = nullptr);

}  // namespace hamilton
