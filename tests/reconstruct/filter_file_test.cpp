// `hamilton filter` through its library function.
#include "reconstruct/filter_file.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/trc.h"
#include "reconstruct/butterworth.h"
#include "tests/reconstruct/gap_fill_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

MarkerTrajectories Noisy() {
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 0.001);
  MarkerTrajectories x = testing::MakeTrajectories({"A", "B"}, 150, 100.0, [&](int m, double t) {
    return Eigen::Vector3d(0.2 * std::sin(2 * M_PI * t) + noise(rng), m + noise(rng), 1.0);
  });
  testing::CutGap(&x, 0, 60, 64);
  testing::CutGap(&x, 1, 5, 145);  // B: runs of 5 and 4 samples, too short for order 2
  return x;
}

TEST(FilterFile, ButterworthOnAC3dKeepsGapsAndMatchesFiltFilt) {
  const std::filesystem::path dir = testing::TempDir();
  const MarkerTrajectories in = Noisy();
  WriteC3dTrajectories(dir / "in.c3d", in);
  const MarkerTrajectories read = ReadC3dTrajectories(dir / "in.c3d");
  TrajectoryFilterOptions options;
  options.cutoff_hz = 8.0;
  const FilterFileSummary s = FilterMarkerFile(dir / "in.c3d", dir / "out.c3d", options);
  EXPECT_EQ(s.filter.runs_filtered, 2);
  EXPECT_EQ(s.filter.short_runs.size(), 2u);
  const MarkerTrajectories out = ReadC3dTrajectories(dir / "out.c3d");
  EXPECT_EQ(out.residuals, read.residuals);
  std::vector<double> run;
  for (int f = 65; f < 150; ++f) run.push_back(read.At(f, 0).x());
  const std::vector<double> y = FiltFilt(DesignButterworthLowPass(2, 8.0, 100.0), run);
  for (int f = 65; f < 150; ++f) EXPECT_NEAR(out.At(f, 0).x(), y[f - 65], 1e-7);  // float storage
  for (int f = 0; f < 5; ++f) EXPECT_EQ(out.At(f, 1), read.At(f, 1));  // too short: as it was
}

TEST(FilterFile, GcvOnATrcAndBadCutoffs) {
  const std::filesystem::path dir = testing::TempDir();
  WriteTrc(dir / "in.trc", Noisy());
  TrajectoryFilterOptions options;
  options.kind = TrajectoryFilterKind::kGcvSpline;
  const FilterFileSummary s = FilterMarkerFile(dir / "in.trc", dir / "out.trc", options);
  EXPECT_EQ(s.filter.runs_filtered, 4);  // GCV needs 4 samples: B's 4-sample run is filtered
  EXPECT_TRUE(std::filesystem::exists(dir / "out.trc"));
  options.kind = TrajectoryFilterKind::kButterworth;
  options.cutoff_hz = 60.0;  // above half of 100 Hz
  try {
    FilterMarkerFile(dir / "in.trc", dir / "bad.trc", options);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("in.trc"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.trc"));
}

}  // namespace
}  // namespace hamilton
