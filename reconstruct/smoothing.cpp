#include "reconstruct/smoothing.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.h"

namespace hamilton {

std::string SmoothingOptions::Check() const {
  if (!(half_window_s >= 0.0)) return "smoothing.half_window_s must not be negative";
  return "";
}

int SmoothingHalfWindow(const SmoothingOptions& options, double rate_hz) {
  if (!(options.half_window_s > 0.0) || !(rate_hz > 0.0)) return 0;
  return std::max(2, static_cast<int>(std::lround(options.half_window_s * rate_hz)));
}

namespace {

// Savitzky-Golay quadratic smoothing weights at the centre of a window of 2k + 1 samples:
// w_i = (3 (3k^2 + 3k - 1) - 15 i^2) / ((2k - 1)(2k + 1)(2k + 3)), i = -k..k.
std::vector<double> Weights(int k) {
  std::vector<double> w(2 * k + 1);
  const double norm = (2.0 * k - 1) * (2.0 * k + 1) * (2.0 * k + 3);
  for (int i = -k; i <= k; ++i)
    w[i + k] = (3.0 * (3.0 * k * k + 3.0 * k - 1.0) - 15.0 * i * i) / norm;
  return w;
}

}  // namespace

void SmoothTrajectories(MarkerTrajectories* trajectories, const SmoothingOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  MarkerTrajectories& x = *trajectories;
  const int k_max = SmoothingHalfWindow(options, x.rate_hz);
  if (k_max < 2) return;
  std::vector<std::vector<double>> weights(k_max + 1);
  for (int k = 2; k <= k_max; ++k) weights[k] = Weights(k);
  std::vector<Eigen::Vector3d> run;
  for (int m = 0; m < x.num_markers(); ++m) {
    int f = 0;
    while (f < x.num_frames) {
      if (!(x.residuals[x.Index(f, m)] > 0.0f)) {
        ++f;
        continue;
      }
      const int start = f;
      run.clear();
      while (f < x.num_frames && x.residuals[x.Index(f, m)] > 0.0f) run.push_back(x.At(f++, m));
      const int n = static_cast<int>(run.size());
      for (int i = 0; i < n; ++i) {
        const int k = std::min({k_max, i, n - 1 - i});
        if (k < 2) continue;
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int j = -k; j <= k; ++j) sum += weights[k][j + k] * run[i + j];
        x.positions[x.Index(start + i, m)] = sum;
      }
    }
  }
}

}  // namespace hamilton
