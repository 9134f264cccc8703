#pragma once
// Gap filling: short gaps inside a marker's trajectory are bridged by a cubic Hermite curve through
// the samples on either side (velocities from finite differences there). Filled samples are marked
// as C3D does, residual 0 and camera mask 0, so that evaluations can count only measured samples.

#include <string>

#include "core/trajectories.h"

namespace hamilton {

struct GapFillOptions {
  // Longest gap filled, in frames; 0 turns filling off. Cubic interpolation stays within a
  // millimetre or so over a few hundredths of a second of human motion, not much longer.
  int max_gap_frames = 0;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct GapFillSummary {
  int gaps_filled = 0;
  int samples_filled = 0;
};

// Fills the gaps of every marker of `trajectories` in place.
GapFillSummary FillGaps(MarkerTrajectories* trajectories, const GapFillOptions& options);

}  // namespace hamilton
