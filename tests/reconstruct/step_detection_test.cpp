#include "reconstruct/step_detection.h"

#include <random>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

// White Gaussian noise of `sigma` per component around `level`, with `shift` added from `at` on.
std::vector<Eigen::Vector2d> Series(int n, double sigma, int at, const Eigen::Vector2d& shift,
                                    uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) {
    Eigen::Vector2d x(0.03 + noise(rng), -0.02 + noise(rng));
    if (i >= at) x += shift;
    out.push_back(x);
  }
  return out;
}

TEST(StepDetection, NoiseFloorIgnoresTheStep) {
  const std::vector<Eigen::Vector2d> series = Series(200, 0.05, 100, {3.0, -2.0}, 1);
  const Eigen::Vector2d sigma = SeriesNoiseFloor(series, 1e-3);
  // 200 samples: the MAD estimate is within ~15 % of the true 0.05 (its relative standard error
  // is about 1.65 / sqrt(n) for first differences); the single step moves one difference only.
  EXPECT_NEAR(sigma.x(), 0.05, 0.0075);
  EXPECT_NEAR(sigma.y(), 0.05, 0.0075);
  EXPECT_EQ(SeriesNoiseFloor({}, 0.2), Eigen::Vector2d(0.2, 0.2));
}

TEST(StepDetection, NoStepInWhiteNoiseOverManySeeds) {
  StepDetectionOptions options;
  options.min_shift = 0.0;  // significance alone decides
  for (uint32_t seed = 1; seed <= 50; ++seed) {
    const std::vector<Eigen::Vector2d> series = Series(120, 0.1, 120, {0, 0}, seed);
    EXPECT_TRUE(FindSteps(series, SeriesNoiseFloor(series, 1e-3), options).empty()) << seed;
  }
}

TEST(StepDetection, FindsOneStepAndItsLevels) {
  const std::vector<Eigen::Vector2d> series = Series(120, 0.1, 47, {0.0, 2.0}, 3);
  const std::vector<SeriesStep> steps = FindSteps(series, SeriesNoiseFloor(series, 1e-3));
  ASSERT_EQ(steps.size(), 1u);
  EXPECT_EQ(steps[0].index, 47);
  // Means of 47 and 73 samples of sigma 0.1: within 4 standard errors (0.06, 0.05).
  EXPECT_NEAR(steps[0].before.y(), -0.02, 0.06);
  EXPECT_NEAR(steps[0].after.y(), 1.98, 0.05);
  EXPECT_GT(steps[0].z, 50.0);
}

TEST(StepDetection, FindsTwoSteps) {
  std::vector<Eigen::Vector2d> series = Series(150, 0.05, 40, {1.0, 0.0}, 4);
  for (int i = 100; i < 150; ++i) series[i] += Eigen::Vector2d(0.0, -1.5);
  const std::vector<SeriesStep> steps = FindSteps(series, SeriesNoiseFloor(series, 1e-3));
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].index, 40);
  EXPECT_EQ(steps[1].index, 100);
}

TEST(StepDetection, SmallStepsAndSpikesAreNotReported) {
  StepDetectionOptions options;
  options.min_shift = 0.25;
  // Significant (z ~ 20) but below the least size.
  std::vector<Eigen::Vector2d> series = Series(200, 0.02, 100, {0.1, 0.0}, 5);
  EXPECT_TRUE(FindSteps(series, SeriesNoiseFloor(series, 1e-3), options).empty());
  // Spikes of one and two samples (a frame whose few matches went wrong) are no steps.
  series = Series(200, 0.02, 200, {0.0, 0.0}, 6);
  series[50] += Eigen::Vector2d(5.0, 0.0);
  series[120] += Eigen::Vector2d(0.0, -4.0);
  series[121] += Eigen::Vector2d(0.0, -4.0);
  EXPECT_TRUE(FindSteps(series, SeriesNoiseFloor(series, 1e-3), options).empty());
}

TEST(StepDetection, OptionsAreChecked) {
  StepDetectionOptions options;
  EXPECT_EQ(options.Check(), "");
  options.min_segment = 1;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(FindSteps({}, {0.1, 0.1}, options), std::invalid_argument);
  EXPECT_THROW(FindSteps({}, {0.0, 0.1}), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
