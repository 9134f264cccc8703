// LabelFit: the rigidity mismatch of a point as a label, and whether one is measured at all.
#include "reconstruct/label_fit.h"

#include <gtest/gtest.h>

#include "tests/reconstruct/label_testing.h"

namespace hamilton {
namespace {

TEST(LabelFit, MeasuredExactlyWhenAMismatchHasAValue) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(30, 0.001, 7);
  const LabelFit fit(walk.humanoid.skeleton);
  MarkerTrajectories t = walk.truth;
  // Gaps of every kind: a marker's whole segment missing in some frames, single samples in others.
  for (int f = 0; f < t.num_frames; ++f)
    for (int m = 0; m < t.num_markers(); ++m)
      if ((f % 3 == 0 && walk.humanoid.skeleton.markers[m].segment % 2 == 0) || (f + m) % 5 == 0)
        t.residuals[t.Index(f, m)] = -1.0f;
  int measured = 0, unmeasured = 0;
  const Eigen::Vector3d p = t.At(1, walk.label_a);
  for (int f = 0; f < t.num_frames; ++f)
    for (int k = 0; k < fit.num_labels(); ++k)
      for (const int skip : {-1, walk.label_a, walk.label_b}) {
        const bool has = fit.Mismatch(t, f, k, p, skip).has_value();
        EXPECT_EQ(fit.Measured(t, f, k, skip), has) << "frame " << f << " label " << k;
        (has ? measured : unmeasured) += 1;
      }
  EXPECT_GT(measured, 0);
  EXPECT_GT(unmeasured, 0);
}

TEST(LabelFit, MismatchIsZeroAtRestDistancesAndGrowsAway) {
  constexpr double kNoiseM = 1e-9;  // the walk's noise: the mismatch at rest is of its order
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(2, kNoiseM, 8);
  const LabelFit fit(walk.humanoid.skeleton);
  const int a = walk.label_a;
  const Eigen::Vector3d p = walk.truth.At(0, a);
  const std::optional<double> at_rest = fit.Mismatch(walk.truth, 0, a, p, a);
  ASSERT_TRUE(at_rest.has_value());
  EXPECT_LT(*at_rest, 100 * kNoiseM);  // the segment keeps its rest distances
  const std::optional<double> moved =
      fit.Mismatch(walk.truth, 0, a, p + Eigen::Vector3d(0.05, 0.0, 0.0), a);
  ASSERT_TRUE(moved.has_value());
  EXPECT_GT(*moved, 0.005);
}

}  // namespace
}  // namespace hamilton
