// The swap detector on a walk whose labels are known: two labels exchanged for a stretch (or one
// label given for a stretch to another marker) are found and repaired; a clean take is left alone.
#include "reconstruct/swap_repair.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/reconstruct/label_testing.h"

namespace hamilton {
namespace {

// Equal positions wherever either is valid, and the same validity.
void ExpectSameTrajectories(const MarkerTrajectories& a, const MarkerTrajectories& b) {
  ASSERT_EQ(a.positions.size(), b.positions.size());
  int differing = 0;
  for (size_t i = 0; i < a.positions.size(); ++i) {
    if ((a.residuals[i] >= 0.0f) != (b.residuals[i] >= 0.0f))
      ++differing;
    else if (a.residuals[i] >= 0.0f && a.positions[i] != b.positions[i])
      ++differing;
  }
  EXPECT_EQ(differing, 0);
}

// 1 mm noise: the rigidity mismatch of a right label stays near 1 mm, far below the 5 mm margin.
constexpr double kNoiseM = 0.001;

TEST(SwapRepair, TwoLabelsExchangedForAStretchAreRepaired) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(240, kNoiseM, 5);
  ASSERT_GE(walk.label_b, 0);
  MarkerTrajectories t = walk.truth;
  ExchangeColumns(walk.label_a, walk.label_b, 60, 139, &t);
  const std::vector<SwapRepair> repairs = RepairSwaps(walk.humanoid.skeleton, {}, &t);
  ASSERT_EQ(repairs.size(), 1u);
  EXPECT_EQ(std::min(repairs[0].label_a, repairs[0].label_b), walk.label_a);
  EXPECT_EQ(std::max(repairs[0].label_a, repairs[0].label_b), walk.label_b);
  EXPECT_EQ(repairs[0].first_frame, 60);
  EXPECT_EQ(repairs[0].last_frame, 139);
  ExpectSameTrajectories(t, walk.truth);
}

TEST(SwapRepair, ALabelGivenToAnotherMarkerMovesToItsOwnColumn) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(240, kNoiseM, 6);
  MarkerTrajectories t = walk.truth;
  // Frames 100..159: marker b's samples sit in column a, column b is empty, a's own are lost.
  for (int f = 100; f < 160; ++f) {
    t.Set(f, walk.label_a, t.At(f, walk.label_b), 0.001f);
    t.residuals[t.Index(f, walk.label_b)] = -1.0f;
  }
  const std::vector<SwapRepair> repairs = RepairSwaps(walk.humanoid.skeleton, {}, &t);
  ASSERT_EQ(repairs.size(), 1u);
  EXPECT_EQ(repairs[0].first_frame, 100);
  EXPECT_EQ(repairs[0].last_frame, 159);
  for (int f = 100; f < 160; ++f) {
    EXPECT_FALSE(t.Valid(f, walk.label_a));
    ASSERT_TRUE(t.Valid(f, walk.label_b));
    EXPECT_EQ(t.At(f, walk.label_b), walk.truth.At(f, walk.label_b));
  }
}

TEST(SwapRepair, ACleanTakeIsLeftAlone) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(240, kNoiseM, 7);
  MarkerTrajectories t = walk.truth;
  EXPECT_TRUE(RepairSwaps(walk.humanoid.skeleton, {}, &t).empty());
  ExpectSameTrajectories(t, walk.truth);
}

TEST(SwapRepair, DisabledOrShortSwapsAreLeftAndOptionsAreChecked) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(120, kNoiseM, 8);
  MarkerTrajectories t = walk.truth;
  ExchangeColumns(walk.label_a, walk.label_b, 30, 31, &t);  // 2 frames < min_frames 3
  EXPECT_TRUE(RepairSwaps(walk.humanoid.skeleton, {}, &t).empty());
  SwapRepairOptions options;
  options.enabled = false;
  ExchangeColumns(walk.label_a, walk.label_b, 60, 99, &t);
  EXPECT_TRUE(RepairSwaps(walk.humanoid.skeleton, options, &t).empty());
  options = {};
  options.swap_factor = 0.5;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(RepairSwaps(walk.humanoid.skeleton, options, &t), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
