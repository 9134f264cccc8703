// FillGaps: which gaps get filled, by which step, and how they are marked (the methods' accuracy
// is in gap_fill_{spline,pattern,rigid}_test.cpp).
#include "reconstruct/gap_fill.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/reconstruct/gap_fill_testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

MarkerTrajectories Walk() {
  return MakeTrajectories({"A", "B"}, 200, 100.0, [](int m, double t) {
    return Eigen::Vector3d(0.5 * t + 0.1 * m, 0.2 * std::sin(3.0 * t), 1.0 + 0.05 * t * t);
  });
}

TEST(GapFill, OffByDefaultAndNeverLongerThanAsked) {
  MarkerTrajectories x = Walk();
  CutGap(&x, 0, 20, 24);    // 5 frames
  CutGap(&x, 0, 100, 149);  // 50 frames
  CutGap(&x, 1, 0, 9);      // before the first sample: never filled
  CutGap(&x, 1, 190, 199);  // after the last: never filled
  EXPECT_EQ(FillGaps(&x, {}).samples_filled, 0);
  GapFillOptions options;
  options.steps = {{FillMethod::kSpline, 10}};
  const GapFillSummary s = FillGaps(&x, options);
  EXPECT_EQ(s.gaps_filled, 1);
  EXPECT_EQ(s.samples_filled, 5);
  EXPECT_EQ(s.samples_by_method[static_cast<int>(FillMethod::kSpline)], 5);
  EXPECT_EQ(s.gaps_left, 1);
  for (int f = 20; f <= 24; ++f) {
    EXPECT_EQ(x.residuals[x.Index(f, 0)], 0.0f);  // filled, as C3D says
    EXPECT_EQ(x.camera_masks[x.Index(f, 0)], 0);
  }
  for (int f : {100, 149}) EXPECT_FALSE(x.Valid(f, 0));
  for (int f : {0, 9, 190, 199}) EXPECT_FALSE(x.Valid(f, 1));
  ASSERT_EQ(s.fills.size(), 1u);
  EXPECT_EQ(s.fills[0].marker, "A");
  EXPECT_EQ(s.fills[0].first_frame, 20);
  EXPECT_EQ(s.fills[0].last_frame, 24);
  EXPECT_EQ(s.fills[0].method, "spline");
}

TEST(GapFill, StepsInOrderWithTheirOwnMaximum) {
  MarkerTrajectories x = Walk();
  x.first_frame = 1000;  // fills.csv frames count from first_frame
  CutGap(&x, 0, 20, 24);
  CutGap(&x, 0, 100, 139);
  CutGap(&x, 1, 100, 139);  // no donor over A's long gap: pattern fails there
  GapFillOptions options;
  options.steps = {{FillMethod::kPattern, 60}, {FillMethod::kQuintic, 8}};
  const GapFillSummary s = FillGaps(&x, options);
  ASSERT_EQ(s.fills.size(), 1u);  // A 20-24 by pattern (donor B); the 40-frame gaps stay
  EXPECT_EQ(s.fills[0].method, "pattern");
  EXPECT_EQ(s.fills[0].first_frame, 1020);
  EXPECT_EQ(s.gaps_left, 2);
  options.steps = {{FillMethod::kRigid, 60}, {FillMethod::kQuintic, 8}};  // rigid needs 3 others
  MarkerTrajectories y = Walk();
  CutGap(&y, 0, 20, 24);
  EXPECT_EQ(FillGaps(&y, options).fills.at(0).method, "quintic");
}

TEST(GapFill, MethodNamesAndChecks) {
  for (int i = 0; i < kNumFillMethods; ++i) {
    FillMethod parsed;
    ASSERT_TRUE(ParseFillMethod(FillMethodName(static_cast<FillMethod>(i)), &parsed));
    EXPECT_EQ(static_cast<int>(parsed), i);
  }
  FillMethod parsed;
  EXPECT_FALSE(ParseFillMethod("kalman", &parsed));
  GapFillOptions options;
  options.steps = {{FillMethod::kSpline, 0}};
  EXPECT_NE(options.Check(), "");
  options.steps = {{FillMethod::kSpline, 5}};
  options.segments = {{"A", "B"}};
  EXPECT_NE(options.Check().find("three"), std::string::npos);
  options.segments.clear();
  options.donor = "Z";
  MarkerTrajectories x = Walk();
  EXPECT_THROW(FillGaps(&x, options), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
