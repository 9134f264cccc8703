// Pattern gap filling: the gap follows a donor's movement.
#include <cmath>

#include <gtest/gtest.h>

#include "reconstruct/gap_fill.h"
#include "tests/reconstruct/gap_fill_testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

// A and B move together (a fixed offset that drifts linearly); C moves on its own.
Eigen::Vector3d Path(int m, double t) {
  const Eigen::Vector3d body(0.8 * t, 0.3 * std::sin(4.0 * t), 1.0 + 0.1 * std::cos(7.0 * t));
  if (m == 0) return body + Eigen::Vector3d(0.05 + 0.01 * t, 0.0, 0.02);
  if (m == 1) return body;
  return Eigen::Vector3d(0.2 * std::cos(5.0 * t), 0.5, 0.3 * std::sin(9.0 * t));
}

TEST(GapFillPattern, FollowsTheDonorExactlyWhenTheOffsetDriftsLinearly) {
  const MarkerTrajectories truth = MakeTrajectories({"A", "B", "C"}, 300, 100.0, Path);
  MarkerTrajectories x = truth;
  CutGap(&x, 0, 100, 199);  // a whole second
  GapFillOptions options;
  options.steps = {{FillMethod::kPattern, 100}};
  const GapFillSummary s = FillGaps(&x, options);  // donor chosen: B keeps its distance best
  ASSERT_EQ(s.samples_filled, 100);
  for (int f = 100; f <= 199; ++f) EXPECT_LT((x.At(f, 0) - truth.At(f, 0)).norm(), 1e-9) << f;
}

TEST(GapFillPattern, AGivenDonorIsUsedAndAnInvalidOneFails) {
  const MarkerTrajectories truth = MakeTrajectories({"A", "B", "C"}, 300, 100.0, Path);
  MarkerTrajectories x = truth;
  CutGap(&x, 0, 100, 129);
  GapFillOptions options;
  options.steps = {{FillMethod::kPattern, 100}};
  options.donor = "C";  // a poor donor, but the one asked for
  ASSERT_EQ(FillGaps(&x, options).samples_filled, 30);
  EXPECT_GT((x.At(115, 0) - truth.At(115, 0)).norm(), 1e-3);
  MarkerTrajectories y = truth;
  CutGap(&y, 0, 100, 129);
  CutGap(&y, 2, 110, 112);  // the donor itself has a gap there
  const GapFillSummary s = FillGaps(&y, options);
  EXPECT_EQ(s.gaps_left, 2);  // A's gap (no donor) and C's own gap (A is not the donor C asks for)
  EXPECT_FALSE(y.Valid(115, 0));
}

}  // namespace
}  // namespace hamilton
