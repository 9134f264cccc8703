// LabelFit: the rigidity mismatch of a point as a label.
#include "reconstruct/label_fit.h"

#include <gtest/gtest.h>

#include "tests/reconstruct/label_testing.h"

namespace hamilton {
namespace {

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
