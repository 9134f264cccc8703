// The confidence of labelled stretches (labels.csv) and the splitting of stretches at repairs.
#include "reconstruct/label_confidence.h"

#include <gtest/gtest.h>

#include "tests/reconstruct/label_testing.h"

namespace hamilton {
namespace {

constexpr double kNoiseM = 0.001;

const LabelRecord* Find(const std::vector<LabelRecord>& records, const std::string& marker,
                        int first_frame) {
  for (const LabelRecord& r : records)
    if (r.marker == marker && r.first_frame == first_frame) return &r;
  return nullptr;
}

TEST(LabelConfidence, RightLabelsAreSureAndAWrongOneIsNot) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(120, kNoiseM, 3);
  const Skeleton& skeleton = walk.humanoid.skeleton;
  MarkerTrajectories t = walk.truth;
  ExchangeColumns(walk.label_a, walk.label_b, 60, 119, &t);
  const int a = walk.label_a;
  const std::vector<LabelRecord> records =
      LabelConfidences(skeleton, t, {{a, 0, 59, false}, {a, 60, 119, false}});
  ASSERT_EQ(records.size(), 2u);
  const LabelRecord* right = Find(records, skeleton.markers[a].name, 0);
  const LabelRecord* wrong = Find(records, skeleton.markers[a].name, 60);
  ASSERT_TRUE(right && wrong);
  // The right label fits to the noise (~1 mm), the next best misfits by centimetres.
  EXPECT_GT(right->confidence, 0.8);
  EXPECT_TRUE(right->flags.empty());
  // The wrong one fits worse than the label it should have: confidence 0.
  EXPECT_EQ(wrong->confidence, 0.0);
}

TEST(LabelConfidence, RepairedStretchesAreSplitAndFlagged) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(120, kNoiseM, 4);
  const Skeleton& skeleton = walk.humanoid.skeleton;
  MarkerTrajectories t = walk.truth;
  const int a = walk.label_a, b = walk.label_b;
  ExchangeColumns(a, b, 40, 79, &t);
  int repaired = 0;
  const std::vector<LabelRecord> records = RepairSwapsAndRateLabels(
      skeleton, {}, {{a, 0, 119, false}, {b, 0, 119, false}}, &t, &repaired);
  EXPECT_EQ(repaired, 1);
  ASSERT_EQ(records.size(), 6u);
  const LabelRecord* inside = Find(records, skeleton.markers[a].name, 40);
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->last_frame, 79);
  EXPECT_TRUE(inside->HasFlag(kSwapRepairedFlag));
  EXPECT_GT(inside->confidence, 0.8);
  const LabelRecord* after = Find(records, skeleton.markers[b].name, 80);
  ASSERT_TRUE(after);
  EXPECT_FALSE(after->HasFlag(kSwapRepairedFlag));
}

TEST(LabelConfidence, StretchesAreTrimmedToValidSamplesAndUnverifiedWithoutMates) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(60, kNoiseM, 5);
  const Skeleton& skeleton = walk.humanoid.skeleton;
  MarkerTrajectories t = walk.truth;
  const int a = walk.label_a;
  // Only a's samples of frames 10..19 remain, and none of its segment mates there.
  for (int f = 0; f < t.num_frames; ++f)
    for (int m = 0; m < t.num_markers(); ++m)
      if ((m == a && (f < 10 || f > 19)) ||
          (m != a && skeleton.markers[m].segment == skeleton.markers[a].segment))
        t.residuals[t.Index(f, m)] = -1.0f;
  const std::vector<LabelRecord> records =
      LabelConfidences(skeleton, t, {{a, 0, 59, false}, {a, 30, 40, false}});
  ASSERT_EQ(records.size(), 1u);  // the second stretch holds no valid sample
  EXPECT_EQ(records[0].first_frame, 10);
  EXPECT_EQ(records[0].last_frame, 19);
  EXPECT_EQ(records[0].confidence, 0.0);
  EXPECT_TRUE(records[0].HasFlag(kUnverifiedFlag));
}

}  // namespace
}  // namespace hamilton
