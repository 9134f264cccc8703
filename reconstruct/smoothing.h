#pragma once
// Smoothing of measured trajectories: a Savitzky-Golay filter (local least-squares quadratic, which
// at the window centre is also exact for cubics) over a short symmetric window, applied within each
// run of consecutive measured samples and never across a gap or a filled sample. At 240 Hz a
// window of +-3 frames (+-12.5 ms) cuts the triangulation noise by about 40 % while human motion,
// smooth on that scale, passes unchanged. Near the ends of a run the window shrinks
// symmetrically; samples with fewer than two neighbours on a side stay as measured.

#include <string>

#include "core/trajectories.h"

namespace hamilton {

struct SmoothingOptions {
  // Half the window, seconds (rounded to frames, at least 2 frames); 0 turns smoothing off.
  double half_window_s = 0.0125;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// Half window in frames for a take at rate_hz (0: off).
int SmoothingHalfWindow(const SmoothingOptions& options, double rate_hz);

// Smooths the measured samples (residual > 0) of every marker in place; residuals and camera masks
// are kept.
void SmoothTrajectories(MarkerTrajectories* trajectories, const SmoothingOptions& options);

}  // namespace hamilton
