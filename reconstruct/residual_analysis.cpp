#include "reconstruct/residual_analysis.h"

#include <cmath>

#include "core/error.h"
#include "reconstruct/butterworth.h"

namespace hamilton {

std::string ResidualAnalysisOptions::Check() const {
  if (order < 1 || order > 10) return "residual_analysis.order must be 1..10";
  if (!(step_hz > 0.0)) return "residual_analysis.step_hz must be positive";
  if (!(max_share > 0.0 && max_share < 0.5))
    return "residual_analysis.max_share must lie between 0 and 0.5";
  if (!(line_from > 0.0 && line_from < 1.0))
    return "residual_analysis.line_from must lie between 0 and 1";
  return "";
}

namespace {

// RMS of x - filtfilt(x) over every usable signal.
double Residual(const std::vector<std::vector<double>>& signals, const IirFilter& filter) {
  double sum = 0.0;
  long count = 0;
  const size_t padding = FiltFiltDefaultPadding(filter);
  for (const std::vector<double>& x : signals) {
    if (x.size() <= padding) continue;
    const std::vector<double> y = FiltFilt(filter, x);
    for (size_t i = 0; i < x.size(); ++i) sum += (x[i] - y[i]) * (x[i] - y[i]);
    count += static_cast<long>(x.size());
  }
  return count > 0 ? std::sqrt(sum / count) : 0.0;
}

}  // namespace

ResidualAnalysisSummary WinterResidualAnalysis(const std::vector<std::vector<double>>& signals,
                                               double rate_hz,
                                               const ResidualAnalysisOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(rate_hz > 0.0, "residual analysis: the rate must be positive");
  ResidualAnalysisSummary s;
  const double max_hz = options.max_share * rate_hz;
  const size_t padding = FiltFiltDefaultPadding(
      DesignButterworthLowPass(options.order, std::min(options.step_hz, 0.49 * rate_hz), rate_hz));
  for (const std::vector<double>& x : signals) s.signals_used += x.size() > padding ? 1 : 0;
  if (s.signals_used == 0) return s;
  for (double fc = options.step_hz; fc <= max_hz + 1e-9; fc += options.step_hz) {
    s.grid_hz.push_back(fc);
    s.residual.push_back(Residual(signals, DesignButterworthLowPass(options.order, fc, rate_hz)));
  }
  if (s.grid_hz.empty()) return s;  // a rate so low that no cutoff fits below max_share of it
  // Least-squares line R = intercept + slope fc over the upper part of the grid.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (size_t i = 0; i < s.grid_hz.size(); ++i) {
    if (s.grid_hz[i] < options.line_from * max_hz) continue;
    n += 1;
    sx += s.grid_hz[i];
    sy += s.residual[i];
    sxx += s.grid_hz[i] * s.grid_hz[i];
    sxy += s.grid_hz[i] * s.residual[i];
  }
  const double det = n * sxx - sx * sx;
  s.noise_slope = det > 0.0 ? (n * sxy - sx * sy) / det : 0.0;
  s.noise_rms = n > 0 ? (sy - s.noise_slope * sx) / n : 0.0;
  // The lowest cutoff whose residual is down to the intercept.
  s.cutoff_hz = s.grid_hz.back();
  for (size_t i = 0; i < s.grid_hz.size(); ++i) {
    if (s.residual[i] > s.noise_rms) continue;
    if (i == 0) {
      s.cutoff_hz = s.grid_hz[0];
    } else {
      const double r0 = s.residual[i - 1], r1 = s.residual[i];
      const double t = r0 > r1 ? (r0 - s.noise_rms) / (r0 - r1) : 1.0;
      s.cutoff_hz = s.grid_hz[i - 1] + t * (s.grid_hz[i] - s.grid_hz[i - 1]);
    }
    break;
  }
  return s;
}

}  // namespace hamilton
