#pragma once
// Winter's residual analysis (D. A. Winter, Biomechanics and Motor Control of Human Movement,
// 4th ed., 2009, section 3.4.4.3): the cutoff of a zero-lag Butterworth low-pass chosen from the
// residual R(fc) = RMS(x - filtered(x, fc)) as a function of the cutoff fc. Above the signal's
// band R(fc) falls on a straight line (what is removed there is noise, whose share falls linearly
// with the band kept); that line's value at fc = 0 estimates the noise RMS, and the cutoff is the
// lowest fc whose residual has come down to that level: below it the filter removes signal too.
//
// Constants (options below): fc on a grid from 0.5 Hz in 0.5 Hz steps to a quarter of the rate,
// the noise line fitted by least squares to the grid points in the upper half of that range, the
// crossing interpolated linearly between grid points. The residual pools every signal given
// (every coordinate of every run of every marker), so one cutoff serves the whole file, as a lab
// usually reports one cutoff per trial.

#include <string>
#include <vector>

namespace hamilton {

struct ResidualAnalysisOptions {
  int order = 2;            // Butterworth order as designed (applied forward and backward)
  double step_hz = 0.5;     // grid step and lowest cutoff, Hz
  double max_share = 0.25;  // highest cutoff on the grid, share of the rate (< 0.5)
  double line_from = 0.5;   // the noise line is fitted from this share of the highest cutoff up
  // Empty when usable, else what is wrong.
  std::string Check() const;
};

struct ResidualAnalysisSummary {
  double cutoff_hz = 0.0;                 // the chosen cutoff; 0 when no signal was long enough
  double noise_rms = 0.0;                 // the noise line's intercept (units of the signals)
  double noise_slope = 0.0;               // its slope, units per Hz
  std::vector<double> grid_hz, residual;  // the residual curve R(fc)
  int signals_used = 0;                   // signals longer than the filter's padding
};

// The residual analysis over `signals`, all sampled at rate_hz. Signals not longer than the
// filtfilt padding take no part. Throws std::invalid_argument for bad options.
ResidualAnalysisSummary WinterResidualAnalysis(const std::vector<std::vector<double>>& signals,
                                               double rate_hz,
                                               const ResidualAnalysisOptions& options = {});

}  // namespace hamilton
