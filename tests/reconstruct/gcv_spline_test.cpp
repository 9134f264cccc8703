#include "reconstruct/gcv_spline.h"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

double Rmse(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0.0;
  for (size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / a.size());
}

// A smooth movement-like signal (metres) at 100 Hz plus white noise of `sigma`.
void NoisySignal(int n, double sigma, unsigned seed, std::vector<double>* truth,
                 std::vector<double>* noisy) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  truth->resize(n);
  noisy->resize(n);
  for (int i = 0; i < n; ++i) {
    const double t = i / 100.0;
    (*truth)[i] = 0.2 * std::sin(2 * M_PI * 0.9 * t) + 0.05 * std::sin(2 * M_PI * 3.1 * t + 1.0) +
                  0.02 * std::cos(2 * M_PI * 5.3 * t);
    (*noisy)[i] = (*truth)[i] + noise(rng);
  }
}

TEST(GcvSpline, LinesPassUnchangedAtAnyLambda) {
  std::vector<double> y(50);
  for (size_t i = 0; i < y.size(); ++i) y[i] = 0.3 - 0.02 * i;
  for (double lambda : {1e-9, 1e-3, 10.0, 1e6}) {
    const std::vector<double> g = SmoothingSpline(y, 100.0, lambda);
    for (size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(g[i], y[i], 1e-9) << lambda;
  }
}

TEST(GcvSpline, LimitsInterpolateAndRegress) {
  std::vector<double> truth, y;
  NoisySignal(60, 0.01, 3, &truth, &y);
  GcvSplineSummary tiny, huge;
  const std::vector<double> g0 = SmoothingSpline(y, 100.0, 1e-14, &tiny);
  EXPECT_LT(Rmse(g0, y), 1e-6);  // lambda -> 0: interpolation
  EXPECT_NEAR(tiny.dof, 60.0, 1e-3);
  SmoothingSpline(y, 100.0, 1e9, &huge);
  EXPECT_NEAR(huge.dof, 2.0, 1e-3);  // lambda -> infinity: the least-squares line
}

TEST(GcvSpline, TraceMatchesTheInfluenceMatrix) {
  // tr(A) from the band recurrence against the diagonal of A built column by column.
  const int n = 25;
  const double lambda = GcvLambdaFromCutoff(8.0, 100.0);
  double trace = 0.0;
  for (int k = 0; k < n; ++k) {
    std::vector<double> e(n, 0.0);
    e[k] = 1.0;
    trace += SmoothingSpline(e, 100.0, lambda)[k];
  }
  GcvSplineSummary s;
  SmoothingSpline(std::vector<double>(n, 0.5), 100.0, lambda, &s);
  EXPECT_NEAR(s.dof, trace, 1e-9);
  EXPECT_NEAR(GcvCutoffFromLambda(lambda, 100.0), 8.0, 1e-12);
}

TEST(GcvSpline, GcvChoiceIsNearTheBestLambda) {
  // Known noise, known truth: the GCV lambda's RMSE is within 15 % of the best lambda's on a
  // fine scan (GCV is asymptotically optimal; 500 samples is well into that regime), and it
  // removes more than half of the noise power (RMSE below sigma / sqrt(2)).
  for (unsigned seed : {1u, 2u, 3u}) {
    std::vector<double> truth, y;
    const double sigma = 0.002;
    NoisySignal(500, sigma, seed, &truth, &y);
    GcvSplineSummary chosen;
    const std::vector<double> g = GcvSmoothingSpline(y, 100.0, {}, &chosen);
    double best = 1e9;
    for (double fc = 1.0; fc <= 40.0; fc *= 1.02)
      best = std::min(best, Rmse(SmoothingSpline(y, 100.0, GcvLambdaFromCutoff(fc, 100.0)), truth));
    const double rmse = Rmse(g, truth);
    EXPECT_LT(rmse, 1.15 * best) << "seed " << seed << " cutoff " << chosen.cutoff_hz;
    EXPECT_LT(rmse, sigma / std::sqrt(2.0)) << seed;
    RecordProperty("seed" + std::to_string(seed) + "_gcv_over_best",
                   std::to_string(rmse / best) + " (gcv " + std::to_string(1000 * rmse) +
                       " mm, best " + std::to_string(1000 * best) + " mm, cutoff " +
                       std::to_string(chosen.cutoff_hz) + " Hz)");
  }
}

}  // namespace
}  // namespace hamilton
