#include "report/solve_residuals.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/report/report_testing.h"

namespace hamilton::report {
namespace {

TEST(AddSolveResiduals, IsZeroOnTheModelAndTheOffsetElsewhere) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const JointsTake motion = testing::ReportMotion(skeleton);
  MarkerTrajectories markers = testing::ReportMarkers(skeleton, motion);
  for (int f = 0; f < markers.num_frames; ++f)  // TOE 2 mm off the model
    if (markers.Valid(f, 3)) markers.positions[markers.Index(f, 3)].z() += 0.002;
  Section section;
  AddSolveResiduals(skeleton, motion, markers, 1000, &section);
  ASSERT_EQ(section.charts.size(), 1u);
  const Chart& chart = section.charts[0];
  EXPECT_EQ(chart.names, (std::vector<std::string>{"PEL", "THI", "SHA", "TOE"}));
  EXPECT_NEAR(chart.series[0][5], 0.0, 1e-4);
  EXPECT_NEAR(chart.series[3][5], 2.0, 1e-4);
  EXPECT_TRUE(std::isnan(chart.series[1][12]));  // THI missing there
  ASSERT_EQ(section.tables.size(), 1u);
  EXPECT_EQ(section.tables[0].rows[3][1], "2.000");
  EXPECT_EQ(section.tables[0].rows[1][2], "40");  // 50 frames less the 10-frame gap
  EXPECT_EQ(section.notes.back(), "50 of 50 frames solved.");
}

TEST(AddSolveResiduals, CountsFramesThatWereNotSolved) {
  const Skeleton skeleton = testing::ReportSkeleton();
  JointsTake motion = testing::ReportMotion(skeleton);
  const MarkerTrajectories markers = testing::ReportMarkers(skeleton, motion);
  motion.poses[3].rotations[1].coeffs().setConstant(std::nan(""));
  Section section;
  AddSolveResiduals(skeleton, motion, markers, 1000, &section);
  EXPECT_EQ(section.notes.back(), "49 of 50 frames solved.");
  EXPECT_TRUE(std::isnan(section.charts[0].series[0][3]));
}

}  // namespace
}  // namespace hamilton::report
