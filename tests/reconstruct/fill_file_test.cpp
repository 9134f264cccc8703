// `hamilton fill` through its library function: files in, files out, errors that name the file.
#include "reconstruct/fill_file.h"

#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/fills_csv.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "tests/reconstruct/gap_fill_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::CutGap;
using testing::MakeTrajectories;

// S1..S4 on one turning body; S1 misses 0.3 s, S2 0.05 s.
MarkerTrajectories Take(MarkerTrajectories* truth) {
  *truth = MakeTrajectories({"S1", "S2", "S3", "S4"}, 200, 100.0, [](int m, double t) {
    const Eigen::Vector3d local[4] = {{0.1, 0, 0}, {0, 0.08, 0}, {0, 0, 0.12}, {-0.05, -0.04, 0}};
    return Eigen::Vector3d(Eigen::AngleAxisd(1.2 * t, Eigen::Vector3d::UnitZ()) * local[m] +
                           Eigen::Vector3d(0.7 * t, 0.0, 1.0));
  });
  MarkerTrajectories x = *truth;
  CutGap(&x, 0, 50, 79);
  CutGap(&x, 1, 120, 124);
  return x;
}

std::string Message(const std::function<void()>& run) {
  try {
    run();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(FillFile, RigidThenSplineOnAC3dWithItsFillsCsv) {
  const std::filesystem::path dir = testing::TempDir();
  MarkerTrajectories truth;
  WriteC3dTrajectories(dir / "in.c3d", Take(&truth));
  FillFileOptions options;
  options.methods = {FillMethod::kRigid, FillMethod::kSpline};
  options.max_gap_s = {0.5, 0.1};
  options.segments = {{"S1", "S2", "S3", "S4"}};
  const FillFileSummary s = FillMarkerFile(dir / "in.c3d", dir / "out.c3d", options);
  EXPECT_EQ(s.max_gap_frames, (std::vector<int>{50, 10}));
  EXPECT_EQ(s.gap_fill.samples_filled, 35);
  EXPECT_EQ(s.fills_csv, dir / "out.fills.csv");
  const std::vector<FillRecord> fills = ReadFillsCsv(dir / "out.fills.csv");
  ASSERT_EQ(fills.size(), 2u);
  EXPECT_EQ(fills[0].marker, "S1");
  EXPECT_EQ(fills[0].first_frame, 50);  // C3D frame 51
  EXPECT_EQ(fills[0].last_frame, 79);
  EXPECT_EQ(fills[0].method, "rigid");  // S2..S4 visible
  EXPECT_EQ(fills[1].method, "rigid");  // S1, S3, S4 visible for S2's gap too
  const MarkerTrajectories out = ReadC3dTrajectories(dir / "out.c3d");
  for (int f = 50; f < 80; ++f) {
    EXPECT_EQ(out.residuals[out.Index(f, 0)], 0.0f);
    EXPECT_LT((out.At(f, 0) - truth.At(f, 0)).norm(), 1e-5);  // float storage
  }
}

TEST(FillFile, TrcWithTheDefaultSplineAndASkeleton) {
  const std::filesystem::path dir = testing::TempDir();
  MarkerTrajectories truth;
  WriteTrc(dir / "in.trc", Take(&truth));
  Skeleton skeleton;
  skeleton.segments = {{"body", -1, Eigen::Vector3d::Zero()}};
  for (const char* name : {"S1", "S2", "S3", "S4"}) skeleton.markers.push_back({name, 0, {}, 1.0});
  WriteSkeletonToml(dir / "skeleton.toml", skeleton);
  FillFileOptions options;  // spline up to 0.1 s: only S2's gap
  FillFileSummary s = FillMarkerFile(dir / "in.trc", dir / "out.trc", options);
  EXPECT_EQ(s.gap_fill.samples_filled, 5);
  EXPECT_EQ(s.gap_fill.gaps_left, 1);
  options.methods = {FillMethod::kRigid};
  options.max_gap_s = {0.3};
  options.skeleton = dir / "skeleton.toml";
  s = FillMarkerFile(dir / "in.trc", dir / "out.trc", options);
  EXPECT_EQ(s.gap_fill.samples_filled, 35);
  EXPECT_EQ(ReadFillsCsv(dir / "out.fills.csv").size(), 2u);
}

TEST(FillFile, BadInputNamesTheFileAndTheMarker) {
  const std::filesystem::path dir = testing::TempDir();
  MarkerTrajectories truth;
  WriteTrc(dir / "in.trc", Take(&truth));
  FillFileOptions options;
  options.donor = "LASI";
  std::string what = Message([&] { FillMarkerFile(dir / "in.trc", dir / "out.trc", options); });
  EXPECT_NE(what.find("in.trc"), std::string::npos) << what;
  EXPECT_NE(what.find("LASI"), std::string::npos) << what;
  options.donor.clear();
  options.segments = {{"S1", "S2", "RASI"}};
  what = Message([&] { FillMarkerFile(dir / "in.trc", dir / "out.trc", options); });
  EXPECT_NE(what.find("RASI"), std::string::npos) << what;
  options.segments.clear();
  options.max_gap_s = {0.001};  // below one frame at 100 Hz
  what = Message([&] { FillMarkerFile(dir / "in.trc", dir / "out.trc", options); });
  EXPECT_NE(what.find("--max-gap"), std::string::npos) << what;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.trc"));
  options.max_gap_s = {0.1, 0.2};  // two values for one method
  EXPECT_NE(options.Check(), "");
  EXPECT_EQ(ParseSegmentOption("shank:A,B,C", "--segment"),
            (std::vector<std::string>{"A", "B", "C"}));
  EXPECT_THROW(ParseSegmentOption("A,B,C", "--segment"), InputError);
  EXPECT_THROW(ParseSegmentOption("shank:A,B", "--segment"), InputError);
}

}  // namespace
}  // namespace hamilton
