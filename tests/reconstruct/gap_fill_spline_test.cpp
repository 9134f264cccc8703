// Spline and quintic gap filling: exact on the polynomials their end fits can represent, and
// smooth at the gap's ends.
#include <cmath>

#include <gtest/gtest.h>

#include "reconstruct/gap_fill.h"
#include "tests/reconstruct/gap_fill_testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

double MaxError(const MarkerTrajectories& x, const MarkerTrajectories& truth, int first, int last) {
  double worst = 0.0;
  for (int f = first; f <= last; ++f) worst = std::max(worst, (x.At(f, 0) - truth.At(f, 0)).norm());
  return worst;
}

MarkerTrajectories Fill(const MarkerTrajectories& truth, FillMethod method, int first, int last) {
  MarkerTrajectories x = truth;
  CutGap(&x, 0, first, last);
  GapFillOptions options;
  options.steps = {{method, last - first + 1}};
  EXPECT_EQ(FillGaps(&x, options).samples_filled, last - first + 1);
  return x;
}

TEST(GapFillSpline, CubicIsExactOnQuadratics) {
  // The end velocities come from least-squares quadratics: exact for a quadratic path.
  const MarkerTrajectories truth = MakeTrajectories({"A"}, 120, 100.0, [](int, double t) {
    return Eigen::Vector3d(0.3 * t * t - t, 0.2 - 0.4 * t * t, 1.0 + 0.1 * t);
  });
  EXPECT_LT(MaxError(Fill(truth, FillMethod::kSpline, 40, 69), truth, 40, 69), 1e-9);
}

TEST(GapFillSpline, QuinticIsExactOnCubics) {
  const MarkerTrajectories truth = MakeTrajectories({"A"}, 120, 100.0, [](int, double t) {
    return Eigen::Vector3d(0.5 * t * t * t - t, 0.3 * t * t, -0.7 * t * t * t + 0.1 * t);
  });
  EXPECT_LT(MaxError(Fill(truth, FillMethod::kQuintic, 40, 69), truth, 40, 69), 1e-9);
  // The cubic method cannot follow the cubic term exactly, but stays close over 0.3 s.
  const double cubic = MaxError(Fill(truth, FillMethod::kSpline, 40, 69), truth, 40, 69);
  EXPECT_GT(cubic, 1e-6);
  EXPECT_LT(cubic, 2e-3);
}

TEST(GapFillSpline, QuinticBeatsCubicOnSmoothMotion) {
  // A 2 Hz swing, 0.25 s gap: matching the end accelerations helps.
  const MarkerTrajectories truth = MakeTrajectories({"A"}, 200, 100.0, [](int, double t) {
    return Eigen::Vector3d(0.2 * std::sin(2 * M_PI * 2.0 * t), 0.1 * std::cos(2 * M_PI * t), 1.0);
  });
  const double cubic = MaxError(Fill(truth, FillMethod::kSpline, 90, 114), truth, 90, 114);
  const double quintic = MaxError(Fill(truth, FillMethod::kQuintic, 90, 114), truth, 90, 114);
  EXPECT_LT(quintic, cubic);
  EXPECT_LT(quintic, 0.01);
}

TEST(GapFillSpline, OneSampleOnASideGivesZeroVelocityThere) {
  MarkerTrajectories x =
      MakeTrajectories({"A"}, 30, 100.0, [](int, double t) { return Eigen::Vector3d(t, 0, 0); });
  CutGap(&x, 0, 0, 8);  // frame 9 alone before the gap
  CutGap(&x, 0, 10, 19);
  GapFillOptions options;
  options.steps = {{FillMethod::kSpline, 10}};
  EXPECT_EQ(FillGaps(&x, options).samples_filled, 10);
  for (int f = 10; f <= 19; ++f) EXPECT_TRUE(x.At(f, 0).allFinite());
}

}  // namespace
}  // namespace hamilton
