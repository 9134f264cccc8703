// The confidence of labelled stretches (labels.csv) and the splitting of stretches at repairs.
#include "reconstruct/label_confidence.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include <gtest/gtest.h>

#include "reconstruct/label_fit.h"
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
  std::vector<SwapRepair> repaired;
  const std::vector<LabelRecord> records = RepairSwapsAndRateLabels(
      skeleton, {}, {{a, 0, 119, false}, {b, 0, 119, false}}, &t, &repaired);
  ASSERT_EQ(repaired.size(), 1u);
  EXPECT_EQ(repaired[0].first_frame, 40);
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

// The confidence by its definition (label_confidence.h), every label's RMS computed: the bounds
// LabelConfidences skips labels with must give the same figure, to the bit.
double DefinedConfidence(const Skeleton& skeleton, const MarkerTrajectories& t, int label,
                         int first, int last) {
  const LabelFit fit(skeleton);
  std::vector<double> sum(skeleton.markers.size(), 0.0);
  std::vector<int> count(skeleton.markers.size(), 0);
  for (int f = first; f <= last; ++f) {
    if (!t.Valid(f, label)) continue;
    for (int k = 0; k < fit.num_labels(); ++k)
      if (const std::optional<double> e = fit.Mismatch(t, f, k, t.At(f, label), label)) {
        sum[k] += *e * *e;
        ++count[k];
      }
  }
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < fit.num_labels(); ++k)
    if (k != label && count[k] > 0) best = std::min(best, std::sqrt(sum[k] / count[k]));
  const double own = std::sqrt(sum[label] / count[label]);
  return std::clamp(1.0 - own / best, 0.0, 1.0);
}

// LabelConfidences on a walk of `frames` frames with labels a and b exchanged in [swap_first,
// swap_last] and the samples `missing(frame, marker)` dropped, over three stretches per marker
// split at the swap: every measured record equals DefinedConfidence to the bit. Returns how many
// records are below 0.5.
int CheckAgainstDefinition(int frames, int seed, int swap_first, int swap_last,
                           const std::function<bool(int, int)>& missing) {
  const testing::LabelledWalk walk = testing::MakeLabelledWalk(frames, kNoiseM, seed);
  const Skeleton& skeleton = walk.humanoid.skeleton;
  MarkerTrajectories t = walk.truth;
  ExchangeColumns(walk.label_a, walk.label_b, swap_first, swap_last, &t);
  for (int f = 0; f < t.num_frames; ++f)
    for (int m = 0; m < t.num_markers(); ++m)
      if (missing(f, m)) t.residuals[t.Index(f, m)] = -1.0f;
  std::vector<LabelStretch> stretches;
  for (int m = 0; m < t.num_markers(); ++m) {
    stretches.push_back({m, 1, swap_first - 1, false});
    stretches.push_back({m, swap_first, swap_last, false});
    stretches.push_back({m, swap_last + 1, frames - 2, false});
  }
  const std::vector<LabelRecord> records = LabelConfidences(skeleton, t, stretches);
  EXPECT_EQ(records.size(), stretches.size());
  int checked = 0, uncertain = 0;
  for (const LabelStretch& s : stretches) {
    int first = s.first_frame, last = s.last_frame;  // trimmed to valid samples, as the records
    while (!t.Valid(first, s.label)) ++first;
    while (!t.Valid(last, s.label)) --last;
    const LabelRecord* record = Find(records, skeleton.markers[s.label].name, first);
    if (record == nullptr) {
      ADD_FAILURE() << skeleton.markers[s.label].name << " from frame " << first;
      continue;
    }
    if (record->HasFlag(kUnverifiedFlag)) continue;
    EXPECT_EQ(record->confidence, DefinedConfidence(skeleton, t, s.label, first, last))
        << skeleton.markers[s.label].name << " from frame " << first;
    ++checked;
    uncertain += record->confidence < 0.5;
  }
  EXPECT_GT(checked, static_cast<int>(stretches.size()) / 2);
  return uncertain;
}

// A swap in the middle (confidences near 0 there), and gaps: every 7th sample of every marker
// missing, shifted by marker.
TEST(LabelConfidence, EqualsTheDefinitionOverEveryLabel) {
  const int uncertain =
      CheckAgainstDefinition(100, 6, 40, 69, [](int f, int m) { return (f + m) % 7 == 0; });
  EXPECT_GE(uncertain, 2);  // the swapped stretches of a and b
}

// The same over long stretches (several 64-frame words of the frame bits, several coarse-bound
// frames), with runs of 5 missing samples.
TEST(LabelConfidence, EqualsTheDefinitionOverLongStretches) {
  const int uncertain =
      CheckAgainstDefinition(300, 7, 130, 199, [](int f, int m) { return (f / 5 + m) % 9 == 0; });
  EXPECT_GE(uncertain, 2);
}

}  // namespace
}  // namespace hamilton
