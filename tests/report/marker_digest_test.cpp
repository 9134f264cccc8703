#include "report/fill_status.h"

#include <gtest/gtest.h>

#include "report/charts.h"
#include "tests/report/report_testing.h"

namespace hamilton::report {
namespace {

// The test session's SHA (marker 2) is filled at frames 30..34; one bin per frame.
StatusGrid Grid(const MarkerTrajectories& markers) { return MakeStatusGrid(markers, 1000); }

TEST(AddFillMethods, ColoursTheFilledBinsByTheirMethod) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const MarkerTrajectories markers =
      testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  StatusGrid grid = Grid(markers);
  ASSERT_EQ(grid.frames_per_bin, 1);
  AddFillMethods(markers,
                 {{"SHA", 30, 32, "spline"}, {"SHA", 33, 34, "rigid"}, {"NOPE", 0, 49, "pattern"}},
                 &grid);
  // NOPE is not in the take: its method is not listed.
  EXPECT_EQ(grid.fill_methods, (std::vector<std::string>{"spline", "rigid"}));
  const auto code = [&](int m, int f) { return grid.codes[m * grid.bins + f]; };
  for (int f = 30; f <= 32; ++f) EXPECT_EQ(code(2, f), kStatusFilledBy + 0) << f;
  for (int f = 33; f <= 34; ++f) EXPECT_EQ(code(2, f), kStatusFilledBy + 1) << f;
  EXPECT_EQ(code(2, 29), kStatusMeasured);
  EXPECT_EQ(code(1, 15), kStatusGap);  // THI's gap stays a gap
}

TEST(AddFillMethods, ABinTakesTheMethodOfMostOfItsFilledSamples) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const MarkerTrajectories markers =
      testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  StatusGrid grid = MakeStatusGrid(markers, 10);  // 5 frames a bin: frames 30..34 are bin 6
  ASSERT_EQ(grid.frames_per_bin, 5);
  AddFillMethods(markers, {{"SHA", 30, 30, "spline"}, {"SHA", 31, 34, "quintic"}}, &grid);
  EXPECT_EQ(grid.codes[2 * grid.bins + 6], kStatusFilledBy + 1);
}

TEST(AddFillMethods, AFilledBinNoRunCoversStaysFilled) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const MarkerTrajectories markers =
      testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  StatusGrid grid = Grid(markers);
  AddFillMethods(markers, {{"SHA", 40, 60, "spline"}}, &grid);  // past the take's end too
  EXPECT_EQ(grid.codes[2 * grid.bins + 31], kStatusFilled);
  EXPECT_EQ(grid.codes[2 * grid.bins + 45], kStatusMeasured);  // not filled in the C3D
}

}  // namespace
}  // namespace hamilton::report
