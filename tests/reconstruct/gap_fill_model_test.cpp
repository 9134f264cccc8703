// The model step of FillGaps (FillMethod::kModel): the model positions it is given, blended onto
// the measured samples at both ends of the gap; nothing without them (the IK itself and the
// accuracy on a synthetic walk: tests/solve/model_fill_test.cpp).
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "reconstruct/gap_fill.h"
#include "tests/reconstruct/gap_fill_testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

Eigen::Vector3d Truth(int m, double t) {
  return Eigen::Vector3d(0.5 * t + 0.1 * m, 0.2 * std::sin(3.0 * t + m), 1.0 + 0.05 * t * t);
}

// The model of a marker: its true path, off by an offset that drifts linearly in time (a model
// whose marker sits a little elsewhere on the segment, and moves with it).
MarkerTrajectories Model(const MarkerTrajectories& x) {
  MarkerTrajectories model = x;
  for (int f = 0; f < x.num_frames; ++f)
    for (int m = 0; m < x.num_markers(); ++m)
      model.Set(f, m,
                Truth(m, f / x.rate_hz) + Eigen::Vector3d(0.01, -0.02, 0.003) * (1.0 + f / 100.0),
                0.0f);
  return model;
}

TEST(ModelFill, FollowsTheModelAndMeetsTheMeasuredEnds) {
  MarkerTrajectories x = MakeTrajectories({"A", "B"}, 200, 100.0, Truth);
  const MarkerTrajectories model = Model(x);
  CutGap(&x, 0, 50, 99);  // 0.5 s
  GapFillOptions options;
  options.steps = {{FillMethod::kModel, 50}};
  const GapFillSummary s = FillGaps(&x, options, &model);
  ASSERT_EQ(s.fills.size(), 1u);
  EXPECT_EQ(s.fills[0].method, "model");
  EXPECT_EQ(s.samples_by_method[static_cast<int>(FillMethod::kModel)], 50);
  // The offset is linear in time, so the blend of its values at the ends removes it exactly.
  for (int f = 50; f <= 99; ++f) {
    EXPECT_LT((x.At(f, 0) - Truth(0, f / 100.0)).norm(), 1e-12) << f;
    EXPECT_EQ(x.residuals[x.Index(f, 0)], 0.0f);
  }
}

TEST(ModelFill, WithoutTheModelTheNextStepFills) {
  MarkerTrajectories x = MakeTrajectories({"A", "B"}, 200, 100.0, Truth);
  CutGap(&x, 0, 50, 54);
  GapFillOptions options;
  options.steps = {{FillMethod::kModel, 50}, {FillMethod::kSpline, 10}};
  EXPECT_EQ(FillGaps(&x, options).fills.at(0).method, "spline");
}

TEST(ModelFill, NotWhereTheModelLacksTheMarkerNorLongerThanAsked) {
  MarkerTrajectories x = MakeTrajectories({"A", "B"}, 200, 100.0, Truth);
  MarkerTrajectories model = Model(x);
  model.Set(70, 0, Eigen::Vector3d::Constant(NAN), -1.0f);  // an unsolved frame
  CutGap(&x, 0, 50, 99);
  CutGap(&x, 1, 20, 80);  // 61 frames, longer than the step's 60
  GapFillOptions options;
  options.steps = {{FillMethod::kModel, 60}};
  const GapFillSummary s = FillGaps(&x, options, &model);
  EXPECT_EQ(s.gaps_filled, 0);
  EXPECT_EQ(s.gaps_left, 2);
  for (int f = 20; f <= 80; ++f) EXPECT_FALSE(x.Valid(f, 1));
}

TEST(ModelFill, TheModelMustMatchTheTrajectories) {
  MarkerTrajectories x = MakeTrajectories({"A", "B"}, 200, 100.0, Truth);
  MarkerTrajectories model = Model(x);
  model.labels = {"B", "A"};
  GapFillOptions options;
  options.steps = {{FillMethod::kModel, 60}};
  EXPECT_THROW(FillGaps(&x, options, &model), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
