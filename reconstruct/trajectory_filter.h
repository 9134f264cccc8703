#pragma once
// Low-pass filtering of marker trajectories: a zero-lag Butterworth (reconstruct/butterworth.h,
// the cutoff given or chosen by Winter's residual analysis, reconstruct/residual_analysis.h) or the
// GCV smoothing spline (reconstruct/gcv_spline.h, its smoothing chosen per coordinate and run).
// Applied to every coordinate of every run of consecutive valid samples (residual >= 0) on its
// own, never across a gap. A run too short for the filter (not longer than filtfilt's padding,
// fewer than 4 samples for the spline) is left as it is and reported. Residuals and camera masks
// are kept. See docs/filters.md.

#include <string>
#include <vector>

#include "core/trajectories.h"
#include "reconstruct/gcv_spline.h"
#include "reconstruct/residual_analysis.h"

namespace hamilton {

enum class TrajectoryFilterKind { kButterworth, kGcvSpline };

struct TrajectoryFilterOptions {
  TrajectoryFilterKind kind = TrajectoryFilterKind::kButterworth;
  // Butterworth design cutoff, Hz (6 Hz is the gait convention); 0: Winter's residual analysis.
  double cutoff_hz = 6.0;
  // Order as designed (scipy.signal.butter(order, ...)), applied forward and backward: 2 is
  // Winter's fourth-order zero-lag filter.
  int order = 2;
  ResidualAnalysisOptions residual_analysis;  // its order is replaced by `order`
  GcvSplineOptions gcv;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// A run of one marker, frames counted from trajectories.first_frame, inclusive.
struct TrajectoryRun {
  std::string marker;
  int first_frame = 0, last_frame = 0;
};

struct TrajectoryFilterSummary {
  double cutoff_hz = 0.0;           // Butterworth: the cutoff used (chosen or given)
  bool cutoff_chosen = false;       // by the residual analysis
  double noise_rms_m = 0.0;         // the residual analysis' noise estimate, metres
  double mean_gcv_cutoff_hz = 0.0;  // GCV spline: mean equivalent cutoff over the coordinates
  int runs_filtered = 0;
  long samples_filtered = 0;
  std::vector<TrajectoryRun> short_runs;  // left as they are
};

// Filters the markers of `trajectories` in place (all of them, or those with selected[m] when
// `selected` is not empty). Throws std::invalid_argument for bad options or a take without a
// positive rate, or a cutoff at or above half the rate.
TrajectoryFilterSummary FilterTrajectories(MarkerTrajectories* trajectories,
                                           const TrajectoryFilterOptions& options,
                                           const std::vector<bool>& selected = {});

}  // namespace hamilton
