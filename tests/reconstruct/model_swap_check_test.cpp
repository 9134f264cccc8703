// Exchange hypotheses from the solved skeleton's predictions (reconstruct/model_swap_check.h): two
// runs that came back together and both misfit their predictions make a hypothesis; records of an
// exchange are split and renamed.
#include "reconstruct/model_swap_check.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

constexpr int kFrames = 100;

MarkerTrajectories Truth() {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A", "B", "C"};
  t.Resize(kFrames);
  for (int f = 0; f < kFrames; ++f)
    for (int m = 0; m < 3; ++m) t.Set(f, m, Eigen::Vector3d(0.06 * m, 0.01 * f, 1.0), 0.0005f);
  return t;
}

void Hide(MarkerTrajectories* t, int m, int first, int last) {
  for (int f = first; f <= last; ++f) t->Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f);
}

TEST(ModelSwapCheck, OptionsAreChecked) {
  EXPECT_EQ(ModelSwapOptions{}.Check(), "");
  ModelSwapOptions o;
  o.improvement = 1.0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.suspect_rms_m = 0.0;
  EXPECT_NE(o.Check(), "");
}

// A and B hidden over 20..39, back exchanged from frame 40 (B's from 42); predictions that fit
// the exchange halfway (the IK's compromise: 30 mm from each point): one hypothesis, over the
// common frames 42..99, with that misfit. C fits and takes part in none.
TEST(ModelSwapCheck, RunsBackTogetherThatMisfitMakeAHypothesis) {
  const MarkerTrajectories truth = Truth();
  MarkerTrajectories markers = truth;
  Hide(&markers, 0, 20, 39);
  Hide(&markers, 1, 20, 41);
  ExchangeColumns(0, 1, 40, kFrames - 1, &markers);  // A missing at 40, 41, B holding A's point
  markers.Set(40, 0, truth.At(40, 1), 0.0005f);
  markers.Set(41, 0, truth.At(41, 1), 0.0005f);
  Hide(&markers, 1, 40, 41);
  MarkerTrajectories predictions = truth;
  for (int f = 40; f < kFrames; ++f)
    for (int m : {0, 1}) predictions.Set(f, m, (truth.At(f, 0) + truth.At(f, 1)) / 2, 0.0f);
  const std::vector<SwapHypothesis> h = FindSwapHypotheses(markers, predictions);
  ASSERT_EQ(h.size(), 1u);
  EXPECT_EQ(h[0].exchange.label_a, 0);
  EXPECT_EQ(h[0].exchange.label_b, 1);
  EXPECT_EQ(h[0].exchange.first_frame, 42);
  EXPECT_EQ(h[0].exchange.last_frame, kFrames - 1);
  EXPECT_NEAR(h[0].rms_m, 0.03, 1e-9);
  EXPECT_NEAR(PairRms(markers, predictions, h[0].exchange), 0.03, 1e-9);
  // Runs that began far apart, or that fit, make none.
  ModelSwapOptions near;
  near.max_start_offset_frames = 1;
  EXPECT_TRUE(FindSwapHypotheses(markers, predictions, near).empty());
  EXPECT_TRUE(FindSwapHypotheses(truth, truth).empty());
  EXPECT_THROW(FindSwapHypotheses(markers, MarkerTrajectories{}), std::invalid_argument);
}

TEST(ModelSwapCheck, RecordsSplitAtTheExchange) {
  std::vector<LabelRecord> records = {
      {"A", 0, 99, 0.9, {}}, {"B", 50, 99, 0.8, {}}, {"C", 0, 99, 0.9, {}}};
  ApplyExchangesToRecords({{0, 1, 60, 79}}, {"A", "B", "C"}, &records);
  ASSERT_EQ(records.size(), 7u);
  EXPECT_EQ(records[0].marker, "A");
  EXPECT_EQ(records[0].last_frame, 59);
  EXPECT_EQ(records[1].marker, "B");
  EXPECT_EQ(records[1].first_frame, 60);
  EXPECT_EQ(records[1].last_frame, 79);
  EXPECT_TRUE(records[1].HasFlag(kSwapRepairedFlag));
  EXPECT_TRUE(records[1].HasFlag(kModelLabelledFlag));
  EXPECT_EQ(records[2].marker, "A");
  EXPECT_EQ(records[2].first_frame, 80);
  EXPECT_EQ(records[3].marker, "B");
  EXPECT_EQ(records[3].last_frame, 59);
  EXPECT_EQ(records[4].marker, "A");
  EXPECT_EQ(records[5].marker, "B");
  EXPECT_EQ(records[5].first_frame, 80);
  EXPECT_EQ(records[6].marker, "C");
}

}  // namespace
}  // namespace hamilton
