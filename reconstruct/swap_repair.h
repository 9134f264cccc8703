#pragma once
// Swap detection and repair on labelled trajectories: two labels exchanged for a stretch of frames
// (or one label given for a stretch to the marker of another, whose own column is empty there) are
// found by the rigidity of their segments (reconstruct/label_fit.h). For a pair of labels (a, b)
// every frame compares the current assignment, mismatch(a, p_a) + mismatch(b, p_b), with the
// exchanged one, mismatch(b, p_a) + mismatch(a, p_b), over the samples present in both readings.
// A frame votes "swapped" when the exchange is better by swap_factor and by swap_margin_m, "not
// swapped" when it is not better at all, and abstains in between or without evidence. A maximal run
// of frames without a "not swapped" vote, holding at least min_frames "swapped" votes, is exchanged
// from its first to its last "swapped" vote. Only labels that misfit somewhere (mismatch above
// swap_margin_m) are examined, each against every other label.
// A swap between two markers of a segment with no third marker seen leaves every distance as it
// was and cannot be found this way.

#include <string>
#include <vector>

#include "core/skeleton.h"
#include "core/trajectories.h"

namespace hamilton {

struct SwapRepairOptions {
  bool enabled = true;
  double swap_factor = 2.0;      // the exchange must fit this many times better
  double swap_margin_m = 0.005;  // and better by this much (metres)
  int min_frames = 3;            // "swapped" votes needed for a repair
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// One repaired stretch: columns a and b exchanged over frames first_frame..last_frame.
struct SwapRepair {
  int label_a = 0;
  int label_b = 0;
  int first_frame = 0;
  int last_frame = 0;  // inclusive
};

// Repairs the swaps in columns 0..skeleton.markers.size()-1 of `trajectories` (column m is
// skeleton.markers[m]; later columns are left alone) and returns them in the order found. Throws
// std::invalid_argument on invalid options or too few columns.
std::vector<SwapRepair> RepairSwaps(const Skeleton& skeleton, const SwapRepairOptions& options,
                                    MarkerTrajectories* trajectories);

// Exchanges columns a and b of `trajectories` over frames first..last (inclusive).
void ExchangeColumns(int a, int b, int first, int last, MarkerTrajectories* trajectories);

}  // namespace hamilton
