#include "reconstruct/trajectory_filter.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "reconstruct/butterworth.h"
#include "tests/reconstruct/gap_fill_testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

// Two markers at 100 Hz: a 1 Hz swing with 1 mm white noise.
MarkerTrajectories Noisy(std::vector<Eigen::Vector3d>* truth) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.001);
  MarkerTrajectories x = MakeTrajectories({"A", "B"}, 300, 100.0, [&](int m, double t) {
    const Eigen::Vector3d p(0.3 * std::sin(2 * M_PI * t) + m, 0.1 * std::cos(2 * M_PI * 0.5 * t),
                            1.0);
    if (truth) truth->push_back(p);
    return Eigen::Vector3d(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  });
  return x;
}

TEST(TrajectoryFilter, RunsBetweenGapsAreFilteredOnTheirOwn) {
  MarkerTrajectories x = Noisy(nullptr);
  CutGap(&x, 0, 100, 104);
  CutGap(&x, 0, 200, 289);  // leaves frames 290..299: 10 samples, the padding of order 2 is 9
  CutGap(&x, 1, 150, 291);  // leaves 292..299: 8 samples, too short
  const MarkerTrajectories before = x;
  const TrajectoryFilterSummary s = FilterTrajectories(&x, {});
  EXPECT_EQ(s.cutoff_hz, 6.0);
  EXPECT_EQ(s.runs_filtered, 4);  // A: 0-99, 105-199, 290-299; B: 0-149
  ASSERT_EQ(s.short_runs.size(), 1u);
  EXPECT_EQ(s.short_runs[0].marker, "B");
  EXPECT_EQ(s.short_runs[0].first_frame, 292);
  EXPECT_EQ(s.short_runs[0].last_frame, 299);
  for (int f = 292; f < 300; ++f) EXPECT_EQ(x.At(f, 1), before.At(f, 1));  // left as it is
  for (int f : {100, 104, 200, 289}) EXPECT_FALSE(x.Valid(f, 0));          // gaps stay gaps
  EXPECT_EQ(x.residuals, before.residuals);
  EXPECT_EQ(x.camera_masks, before.camera_masks);
  // Each run is exactly filtfilt of that run alone.
  const IirFilter filter = DesignButterworthLowPass(2, 6.0, 100.0);
  std::vector<double> run;
  for (int f = 105; f < 200; ++f) run.push_back(before.At(f, 0).y());
  const std::vector<double> y = FiltFilt(filter, run);
  for (int f = 105; f < 200; ++f) EXPECT_DOUBLE_EQ(x.At(f, 0).y(), y[f - 105]);
}

TEST(TrajectoryFilter, ResidualAnalysisAndGcvReduceTheNoise) {
  std::vector<Eigen::Vector3d> truth;
  const MarkerTrajectories noisy = Noisy(&truth);
  auto rmse = [&](const MarkerTrajectories& x) {
    double sum = 0.0;
    for (size_t i = 0; i < truth.size(); ++i) sum += (x.positions[i] - truth[i]).squaredNorm();
    return std::sqrt(sum / (3.0 * truth.size()));
  };
  const double raw = rmse(noisy);
  EXPECT_NEAR(raw, 0.001, 0.0001);
  TrajectoryFilterOptions winter;
  winter.cutoff_hz = 0.0;
  MarkerTrajectories a = noisy;
  const TrajectoryFilterSummary sa = FilterTrajectories(&a, winter);
  EXPECT_TRUE(sa.cutoff_chosen);
  EXPECT_GT(sa.cutoff_hz, 1.0);
  EXPECT_LT(sa.cutoff_hz, 10.0);
  EXPECT_NEAR(sa.noise_rms_m, 0.001, 0.0002);
  EXPECT_LT(rmse(a), 0.5 * raw);
  TrajectoryFilterOptions gcv;
  gcv.kind = TrajectoryFilterKind::kGcvSpline;
  MarkerTrajectories b = noisy;
  const TrajectoryFilterSummary sb = FilterTrajectories(&b, gcv);
  EXPECT_GT(sb.mean_gcv_cutoff_hz, 0.5);
  EXPECT_LT(rmse(b), 0.5 * raw);
}

TEST(TrajectoryFilter, SelectionAndChecks) {
  MarkerTrajectories x = Noisy(nullptr);
  const MarkerTrajectories before = x;
  FilterTrajectories(&x, {}, {false, true});
  EXPECT_EQ(x.At(50, 0), before.At(50, 0));
  EXPECT_NE(x.At(50, 1), before.At(50, 1));
  TrajectoryFilterOptions winter;
  winter.cutoff_hz = 0.0;
  MarkerTrajectories short_runs = MakeTrajectories(
      {"A"}, 9, 100.0, [](int, double t) { return Eigen::Vector3d(t, 0, 0); });  // padding 9
  const TrajectoryFilterSummary none = FilterTrajectories(&short_runs, winter);
  EXPECT_EQ(none.cutoff_hz, 0.0);
  EXPECT_EQ(none.runs_filtered, 0);
  EXPECT_EQ(none.short_runs.size(), 1u);
  TrajectoryFilterOptions bad;
  bad.order = 0;
  EXPECT_NE(bad.Check(), "");
  TrajectoryFilterOptions high;
  high.cutoff_hz = 50.0;  // half the rate
  EXPECT_THROW(FilterTrajectories(&x, high), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
