#include "reconstruct/residual_analysis.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

// Three signals of gait-like content (below 4 Hz) at 100 Hz with white noise of sigma.
std::vector<std::vector<double>> Signals(double sigma) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<std::vector<double>> signals(3, std::vector<double>(400));
  for (size_t s = 0; s < signals.size(); ++s)
    for (size_t i = 0; i < signals[s].size(); ++i) {
      const double t = i / 100.0;
      signals[s][i] = 0.1 * std::sin(2 * M_PI * (0.9 + 0.3 * s) * t + s) +
                      0.02 * std::sin(2 * M_PI * 3.7 * t) + noise(rng);
    }
  return signals;
}

TEST(ResidualAnalysis, InterceptEstimatesTheNoiseAndTheCutoffSitsAboveTheSignal) {
  const double sigma = 0.001;
  const ResidualAnalysisSummary s = WinterResidualAnalysis(Signals(sigma), 100.0);
  EXPECT_EQ(s.signals_used, 3);
  ASSERT_EQ(s.grid_hz.size(), s.residual.size());
  EXPECT_EQ(s.grid_hz.size(), 50u);  // 0.5 .. 25 Hz
  // White noise: the residual line's value at 0 Hz is the noise RMS (within sampling spread).
  EXPECT_NEAR(s.noise_rms, sigma, 0.15 * sigma);
  EXPECT_LT(s.noise_slope, 0.0);
  // The content ends at 3.7 Hz; the cutoff lies above it and well below the noise band's top.
  EXPECT_GT(s.cutoff_hz, 3.7);
  EXPECT_LT(s.cutoff_hz, 12.0);
}

TEST(ResidualAnalysis, MoreNoiseLowersTheCutoff) {
  const double quiet = WinterResidualAnalysis(Signals(0.0002), 100.0).cutoff_hz;
  const double noisy = WinterResidualAnalysis(Signals(0.005), 100.0).cutoff_hz;
  EXPECT_LT(noisy, quiet);
}

TEST(ResidualAnalysis, ShortSignalsTakeNoPartAndBadOptionsAreNamed) {
  const ResidualAnalysisSummary s =
      WinterResidualAnalysis({std::vector<double>(9, 1.0)}, 100.0);  // order 2 pads 9
  EXPECT_EQ(s.signals_used, 0);
  EXPECT_EQ(s.cutoff_hz, 0.0);
  // At 1 Hz no cutoff of the 0.5 Hz grid lies below a quarter of the rate.
  EXPECT_EQ(WinterResidualAnalysis(Signals(0.001), 1.0).cutoff_hz, 0.0);
  ResidualAnalysisOptions bad;
  bad.max_share = 0.6;
  EXPECT_NE(bad.Check().find("max_share"), std::string::npos);
  EXPECT_THROW(WinterResidualAnalysis({}, 100.0, bad), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
