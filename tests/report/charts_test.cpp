#include "report/charts.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/report/report_testing.h"

namespace hamilton::report {
namespace {

using testing::kReportFrames;

TEST(FramesPerBin, KeepsShortSeriesWhole) {
  EXPECT_EQ(FramesPerBin(100, 2000), 1);
  EXPECT_EQ(FramesPerBin(144000, 2000), 72);
  EXPECT_EQ(FramesPerBin(2001, 2000), 2);
}

TEST(MakeChart, KeepsEveryFrameOfAShortSeries) {
  const float nan = std::nanf("");
  const Chart chart = MakeChart("t", "mm", 10.0, 10, {"a"}, {{1, 3, nan, 5}});
  ASSERT_EQ(chart.time_s.size(), 4u);
  EXPECT_FLOAT_EQ(chart.time_s[3], 0.3f);
  EXPECT_FLOAT_EQ(chart.series[0][1], 3.0f);
  EXPECT_TRUE(std::isnan(chart.series[0][2]));
}

TEST(MakeChart, ALongSeriesIsAMinMaxEnvelopeAtTheSpansEnds) {
  std::vector<float> values(25, 1.0f);
  values[7] = 9.0f;  // a one-frame peak, which a mean per span would flatten
  values[6] = -2.0f;
  const Chart chart = MakeChart("t", "mm", 10.0, 10, {"a"}, {values});
  // 25 frames in at most 10 points: 5 spans of 5 frames, each its minimum and maximum in the
  // order they occur, at its first and last frame.
  ASSERT_EQ(chart.time_s.size(), 10u);
  EXPECT_FLOAT_EQ(chart.time_s[0], 0.0f);
  EXPECT_FLOAT_EQ(chart.time_s[1], 0.4f);
  EXPECT_FLOAT_EQ(chart.time_s[2], 0.5f);
  EXPECT_FLOAT_EQ(chart.time_s[9], 2.4f);
  ASSERT_EQ(chart.series[0].size(), 10u);
  EXPECT_FLOAT_EQ(chart.series[0][2], -2.0f);  // frame 6 before frame 7
  EXPECT_FLOAT_EQ(chart.series[0][3], 9.0f);
  EXPECT_FLOAT_EQ(chart.series[0][0], 1.0f);
  EXPECT_FLOAT_EQ(chart.series[0][1], 1.0f);
}

TEST(MakeStatusGrid, TellsMeasuredFilledAndMissing) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const MarkerTrajectories markers =
      testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  const StatusGrid grid = MakeStatusGrid(markers, 10);  // 5 frames a bin
  ASSERT_EQ(grid.bins, 10);
  EXPECT_EQ(grid.frames_per_bin, 5);
  const auto code = [&](int marker, int bin) { return grid.codes[marker * grid.bins + bin]; };
  EXPECT_EQ(code(0, 0), kStatusMeasured);
  EXPECT_EQ(code(1, 2), kStatusGap);  // THI missing at frames 10..19
  EXPECT_EQ(code(1, 3), kStatusGap);
  EXPECT_EQ(code(1, 4), kStatusMeasured);
  EXPECT_EQ(code(2, 6), kStatusFilled);                  // SHA filled at frames 30..34
  const StatusGrid coarse = MakeStatusGrid(markers, 4);  // 13 frames a bin: 0..12 part missing
  EXPECT_EQ(coarse.codes[1 * coarse.bins + 0], kStatusPartGap);
}

TEST(ResidualChart, IsInMillimetresAndSkipsFilledSamples) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const MarkerTrajectories markers =
      testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  const Chart chart = ResidualChart(markers, 1000);
  EXPECT_EQ(chart.unit, "mm");
  EXPECT_NEAR(chart.series[0][0], 0.5f, 1e-6);
  EXPECT_TRUE(std::isnan(chart.series[1][15]));  // missing
  EXPECT_TRUE(std::isnan(chart.series[2][31]));  // filled: no residual
}

TEST(RaysChart, CountsTheCamerasOfEachMeasuredSample) {
  const Skeleton skeleton = testing::ReportSkeleton();
  MarkerTrajectories markers = testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  markers.camera_masks[markers.Index(0, 0)] = 0b1011;   // cameras 1, 2 and 4
  markers.camera_masks[markers.Index(31, 2)] = 0b1111;  // a filled sample: no rays counted
  const Chart chart = RaysChart(markers, 1000);
  EXPECT_EQ(chart.unit, "cameras");
  EXPECT_EQ(chart.series[0][0], 3.0f);
  EXPECT_TRUE(std::isnan(chart.series[1][15]));  // missing
  EXPECT_TRUE(std::isnan(chart.series[2][31]));  // filled
}

TEST(JointAngleCharts, GiveTheKnownRotationInDegrees) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const JointsTake motion = testing::ReportMotion(skeleton);
  const std::vector<Chart> charts = JointAngleCharts(motion, 100.0, 1000);
  ASSERT_EQ(charts.size(), 3u);
  const Chart& thigh = charts[1];
  EXPECT_EQ(thigh.title, "thigh");
  for (int f = 0; f < kReportFrames; ++f) {
    EXPECT_NEAR(thigh.series[0][f], 30.0 * f / kReportFrames, 1e-4);
    EXPECT_NEAR(thigh.series[1][f], 0.0, 1e-4);
    EXPECT_NEAR(thigh.series[2][f], 0.0, 1e-4);
  }
}

TEST(JointAngleCharts, StayContinuousThroughPlusMinus180) {
  JointsTake take;
  take.segments = {"root"};
  for (int f = 0; f < 20; ++f) {
    SkeletonPose pose;
    const double angle = (170.0 + f) * std::numbers::pi / 180.0;  // crosses 180 deg
    pose.rotations = {Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()))};
    take.poses.push_back(pose);
  }
  const Chart chart = JointAngleCharts(take, 100.0, 1000)[0];
  for (int f = 1; f < 20; ++f) EXPECT_NEAR(chart.series[2][f] - chart.series[2][f - 1], 1.0, 1e-3);
}

}  // namespace
}  // namespace hamilton::report
