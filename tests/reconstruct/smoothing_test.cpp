#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "reconstruct/smoothing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// One marker on a cubic path at 240 Hz; `missing` frames are gaps.
MarkerTrajectories Cubic(int frames, const std::vector<int>& missing, double noise,
                         std::vector<Eigen::Vector3d>* truth) {
  MarkerTrajectories x;
  x.rate_hz = 240.0;
  x.labels = {"A"};
  x.Resize(frames);
  std::mt19937 rng(41);
  std::normal_distribution<double> n(0.0, noise);
  truth->clear();
  for (int f = 0; f < frames; ++f) {
    const double t = f / x.rate_hz;
    const Eigen::Vector3d p(0.5 * t * t * t - t, 0.3 * t * t, 1.0 + 0.1 * t);
    truth->push_back(p);
    if (std::find(missing.begin(), missing.end(), f) != missing.end()) continue;
    x.Set(f, 0, p + Eigen::Vector3d(n(rng), n(rng), n(rng)), 0.0005f, 3);
  }
  return x;
}

TEST(Smoothing, ExactForCubicsAndReducesNoise) {
  std::vector<Eigen::Vector3d> truth;
  MarkerTrajectories exact = Cubic(200, {50, 51}, 0.0, &truth);
  SmoothTrajectories(&exact, {});
  for (int f = 0; f < 200; ++f) {
    if (exact.Valid(f, 0)) {
      EXPECT_LT((exact.At(f, 0) - truth[f]).norm(), 1e-9) << f;
    }
  }

  MarkerTrajectories noisy = Cubic(2000, {}, 0.001, &truth);
  double before = 0.0, after = 0.0;
  for (int f = 0; f < 2000; ++f) before += (noisy.At(f, 0) - truth[f]).squaredNorm();
  SmoothTrajectories(&noisy, {});
  for (int f = 0; f < 2000; ++f) after += (noisy.At(f, 0) - truth[f]).squaredNorm();
  // +-3 frames at 240 Hz: the quadratic Savitzky-Golay variance factor is 1/3.
  EXPECT_NEAR(after / before, 1.0 / 3.0, 0.05);
  EXPECT_EQ(SmoothingHalfWindow({}, 240.0), 3);
  EXPECT_EQ(SmoothingHalfWindow({}, 120.0), 2);
  EXPECT_EQ(SmoothingHalfWindow({0.0}, 240.0), 0);
}

}  // namespace
}  // namespace hamilton
