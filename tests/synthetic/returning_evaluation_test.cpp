// The evaluation of markers coming back after a whole-segment occlusion
// (synthetic/evaluation/returning_evaluation.h) and truth/segment_occlusions.csv, both ways.
#include "synthetic/evaluation/returning_evaluation.h"

#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "synthetic/humanoid.h"
#include "synthetic/segment_occlusion.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

MarkerTrajectories Line(const std::vector<std::string>& labels, int frames) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = labels;
  t.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < t.num_markers(); ++m)
      t.Set(f, m, Eigen::Vector3d(0.1 * m, 0.01 * f, 1.0), 0.0005f);
  return t;
}

TEST(ReturningEvaluation, SegmentOcclusionsCsvRoundTrip) {
  const Skeleton skeleton = MakeHumanoid().skeleton;
  const std::vector<LongOcclusion> b =
      SegmentBlackouts(skeleton, {{"foot_r", 0.5, 0.25}}, 100, 200);
  const std::filesystem::path path = testing::TempDir() / "segment_occlusions.csv";
  WriteSegmentOcclusionsCsv(path, skeleton, b);
  const std::vector<HiddenMarker> hidden = ReadSegmentOcclusionsCsv(path);
  ASSERT_EQ(hidden.size(), b.size());
  for (size_t i = 0; i < b.size(); ++i) {
    EXPECT_EQ(hidden[i].segment, "foot_r");
    EXPECT_EQ(hidden[i].marker, skeleton.markers[b[i].marker].name);
    EXPECT_EQ(hidden[i].first_frame, 50);
    EXPECT_EQ(hidden[i].last_frame, 74);
  }
  std::ofstream(path) << "segment,marker,first_frame,last_frame\nfoot_r,RHEE,9,3\n";
  EXPECT_NE(testing::InputErrorOf([&] { ReadSegmentOcclusionsCsv(path); }).find("line 2"),
            std::string::npos);
}

// Marker B hidden over 10..19; in the window 20..29 the output has it right over 20..24, misses
// 25..26 and holds C's point under B's label over 27..29 (C itself then unlabelled there).
TEST(ReturningEvaluation, CountsCoverageAndWrongLabels) {
  const MarkerTrajectories truth = Line({"A", "B", "C"}, 40);
  MarkerTrajectories output = truth;
  for (int f = 10; f <= 26; ++f)
    if (f < 20 || f > 24) output.Set(f, 1, Eigen::Vector3d::Constant(NAN), -1.0f);
  for (int f = 27; f <= 29; ++f) {
    output.Set(f, 1, truth.At(f, 2), 0.0005f);
    output.Set(f, 2, Eigen::Vector3d::Constant(NAN), -1.0f);
  }
  const ReturningEvaluation e =
      EvaluateReturning(output, truth, {}, {{"seg", "B", 10, 19}}, 10, 0.01);
  EXPECT_EQ(e.hidden_markers, 1);
  EXPECT_EQ(e.truth_samples, 10);
  EXPECT_EQ(e.covered_samples, 5);
  EXPECT_DOUBLE_EQ(e.coverage, 0.5);
  EXPECT_EQ(e.labelled_samples, 8);
  EXPECT_EQ(e.right_samples, 5);
  EXPECT_DOUBLE_EQ(e.label_accuracy, 5.0 / 8.0);
  EXPECT_EQ(e.taken_by_other_label, 0);
  EXPECT_EQ(e.fully_returned, 0);
  // B's point held by C's label is taken by another label.
  MarkerTrajectories swapped = truth;
  for (int f = 20; f <= 29; ++f) {
    swapped.Set(f, 2, truth.At(f, 1), 0.0005f);
    swapped.Set(f, 1, truth.At(f, 2), 0.0005f);
  }
  const ReturningEvaluation s =
      EvaluateReturning(swapped, truth, {}, {{"seg", "B", 10, 19}}, 10, 0.01);
  EXPECT_EQ(s.taken_by_other_label, 10);
  EXPECT_EQ(s.right_samples, 0);
  const ReturningEvaluation all =
      EvaluateReturning(truth, truth, {}, {{"seg", "B", 10, 19}}, 10, 0.01);
  EXPECT_EQ(all.fully_returned, 1);
  EXPECT_DOUBLE_EQ(all.label_accuracy, 1.0);
  EXPECT_NE(ReturningJson(&all).find("\"fully_returned\": 1"), std::string::npos);
  EXPECT_EQ(ReturningJson(nullptr), ", \"returning\": null");
}

}  // namespace
}  // namespace hamilton
