// Gap filling in a session (app/session_fill.h): session.toml's [fill] steps at the session's
// rate, and the model pass after solve, which takes the first pass's fills out, solves the
// measured samples and fills every gap again in the steps' order, rewriting results/markers.c3d,
// markers.trc and fills.csv.
#include "app/session_fill.h"

#include <cmath>
#include <filesystem>
#include <utility>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/fills_csv.h"
#include "core/io/markers_io.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "tests/solve/model_fill_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::LabelIndex;

void Cut(MarkerTrajectories* x, int m, int first, int last) {
  for (int f = first; f <= last; ++f) x->Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f, 0);
}

SessionConfig Session(std::vector<std::string> methods, std::vector<double> max_gap_s) {
  SessionConfig session;
  session.rate_hz = 120.0;
  session.cameras = {"cam_01", "cam_02"};
  session.fill = SessionFill{std::move(methods), std::move(max_gap_s)};
  return session;
}

TEST(SessionFill, StepsAtTheSessionsRate) {
  const GapFillOptions options =
      SessionGapFillOptions(Session({"spline", "model"}, {0.05, 0.5}), "session.toml");
  ASSERT_EQ(options.steps.size(), 2u);
  EXPECT_EQ(options.steps[0].method, FillMethod::kSpline);
  EXPECT_EQ(options.steps[0].max_gap_frames, 6);
  EXPECT_EQ(options.steps[1].method, FillMethod::kModel);
  EXPECT_EQ(options.steps[1].max_gap_frames, 60);
  EXPECT_TRUE(HasModelStep(options));
  EXPECT_TRUE(SessionGapFillOptions(SessionConfig{}, "session.toml").steps.empty());
  EXPECT_THROW(SessionGapFillOptions(Session({"kalman"}, {0.1}), "session.toml"), InputError);
  EXPECT_THROW(SessionGapFillOptions(Session({"spline"}, {0.001}), "session.toml"), InputError);
}

// A session after reconstruct (first pass: spline, the model step skipped) and solve.
TEST(SessionFill, ModelPassRefillsFromTheMeasuredSamplesInTheStepsOrder) {
  const double sigma = 0.0005;
  const testing::SyntheticWalk walk = testing::MakeSyntheticWalk(240, 120.0, sigma, 21);
  const fs::path dir = testing::TempDir();
  fs::create_directories(dir / "results");
  WriteSkeletonToml(dir / "skeleton.toml", walk.humanoid.skeleton);
  MarkerTrajectories x = walk.measured;
  const int knee = LabelIndex(x, "LKNE"), ankle = LabelIndex(x, "LANK");
  Cut(&x, knee, 50, 54);     // 5 frames: spline's (up to 6), before the model
  Cut(&x, ankle, 100, 159);  // 60 frames: the model's
  const GapFillOptions options =
      SessionGapFillOptions(Session({"spline", "model"}, {0.05, 0.5}), dir / "session.toml");
  MarkerTrajectories first_pass = x;
  const GapFillSummary first = FillGaps(&first_pass, options);  // what reconstruct does
  ASSERT_EQ(first.gaps_filled, 1);
  WriteC3dTrajectories(dir / "results" / "markers.c3d", first_pass);
  WriteTrc(dir / "results" / "markers.trc", first_pass);
  WriteFillsCsv(dir / "results" / "fills.csv", first.fills);

  const SessionModelFillSummary s = FillSessionGapsWithModel(dir, options);
  EXPECT_EQ(s.first_pass_runs, 1);
  EXPECT_EQ(s.model.solve.solved_frames, 240);
  std::vector<FillRecord> fills = ReadFillsCsv(dir / "results" / "fills.csv");
  ASSERT_EQ(fills.size(), 2u);
  if (fills[0].marker != "LKNE") std::swap(fills[0], fills[1]);
  EXPECT_EQ(fills[0].marker, "LKNE");
  EXPECT_EQ(fills[0].method, "spline");
  EXPECT_EQ(fills[1].marker, "LANK");
  EXPECT_EQ(fills[1].method, "model");
  EXPECT_EQ(fills[1].first_frame, 100);
  EXPECT_EQ(fills[1].last_frame, 159);
  for (const fs::path& file : {dir / "results" / "markers.c3d", dir / "results" / "markers.trc"}) {
    const MarkerTrajectories back = ReadMarkerTrajectories(file);
    double sum = 0.0;
    for (int f = 100; f <= 159; ++f) {
      ASSERT_TRUE(back.Valid(f, ankle)) << file << " " << f;
      sum += (back.At(f, ankle) - walk.truth.At(f, ankle)).squaredNorm();
    }
    // The bound of tests/solve/model_fill_test.cpp: twice the RMS the two noisy ends give.
    EXPECT_LT(std::sqrt(sum / 60.0), 2.0 * std::sqrt(2.0) * sigma) << file;
    // The spline fill is the first pass's again (C3D stores millimetres as floats).
    for (int f = 50; f <= 54; ++f)
      EXPECT_LT((back.At(f, knee) - first_pass.At(f, knee)).norm(), 1e-5) << file << " " << f;
  }
  const MarkerTrajectories c3d = ReadMarkerTrajectories(dir / "results" / "markers.c3d");
  EXPECT_EQ(c3d.residuals[c3d.Index(120, ankle)], 0.0f);  // filled, as C3D says
}

TEST(SessionFill, ModelPassNeedsTheSkeleton) {
  const fs::path dir = testing::TempDir();
  EXPECT_THROW(FillSessionGapsWithModel(
                   dir, SessionGapFillOptions(Session({"model"}, {0.5}), dir / "session.toml")),
               InputError);
}

}  // namespace
}  // namespace hamilton
