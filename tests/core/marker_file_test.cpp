#include "core/io/marker_file.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/trc.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// Two markers and one Vicon-style angle point (listed in POINT:ANGLES), a subject group, float
// storage in mm; marker A misses frame 3.
C3dFile SmallC3d() {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A", "LKneeAngles", "B"};
  t.Resize(6);
  for (int f = 0; f < 6; ++f)
    for (int m = 0; m < 3; ++m) t.Set(f, m, Eigen::Vector3d(0.1 * f, m, 1.0), 0.0004f, 5);
  t.Set(3, 0, Eigen::Vector3d::Constant(NAN), -1.0f, 0);
  C3dFile file = C3dFromTrajectories(t);
  file.Set("POINT", C3dParameter::Strings("ANGLES", {"LKneeAngles"}));
  file.Set("SUBJECTS", C3dParameter::Strings("NAMES", {"Jane"}));
  return file;
}

TEST(MarkerFile, C3dKeepsEverythingButTheMarkersItChanges) {
  const std::filesystem::path dir = testing::TempDir();
  WriteC3d(dir / "in.c3d", SmallC3d());
  MarkerFile file = ReadMarkerFile(dir / "in.c3d");
  ASSERT_TRUE(file.is_c3d);
  ASSERT_EQ(file.trajectories.labels, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(file.c3d_points, (std::vector<int>{0, 2}));
  EXPECT_EQ(file.other_points, (std::vector<std::string>{"LKneeAngles"}));
  // Fill A at frame 3 (residual 0) and move B at frame 1.
  file.trajectories.Set(3, 0, Eigen::Vector3d(0.3, 0.0, 1.0), 0.0f, 0);
  file.trajectories.positions[file.trajectories.Index(1, 1)].x() = 0.5;
  WriteMarkerFile(dir / "out.c3d", file);
  const C3dFile out = ReadC3d(dir / "out.c3d");
  EXPECT_EQ(out.num_points, 3);
  EXPECT_EQ(out.Point(3, 0).residual, 0.0f);
  EXPECT_NEAR(out.Point(3, 0).x, 300.0f, 1e-3);
  EXPECT_NEAR(out.Point(1, 2).x, 500.0f, 1e-3);
  EXPECT_EQ(out.Point(1, 2).residual, SmallC3d().Point(1, 2).residual);  // measured stays measured
  EXPECT_EQ(out.Point(1, 2).camera_mask, 5);
  const C3dFile in = SmallC3d();
  for (int f = 0; f < 6; ++f) {  // the angle point as it was
    EXPECT_EQ(out.Point(f, 1).x, in.Point(f, 1).x);
    EXPECT_EQ(out.Point(f, 1).residual, in.Point(f, 1).residual);
  }
  ASSERT_NE(out.Find("SUBJECTS", "NAMES"), nullptr);
  EXPECT_EQ(out.Find("SUBJECTS", "NAMES")->String(), "Jane");
}

TEST(MarkerFile, TrcAndCrossTypesAndBadExtensions) {
  const std::filesystem::path dir = testing::TempDir();
  WriteC3d(dir / "in.c3d", SmallC3d());
  const MarkerFile file = ReadMarkerFile(dir / "in.c3d");
  WriteMarkerFile(dir / "out.trc", file);
  const MarkerTrajectories trc = ReadTrc(dir / "out.trc");
  EXPECT_EQ(trc.labels, file.trajectories.labels);
  const MarkerFile again = ReadMarkerFile(dir / "out.trc");
  EXPECT_FALSE(again.is_c3d);
  WriteMarkerFile(dir / "back.c3d", again);
  EXPECT_EQ(ReadC3d(dir / "back.c3d").num_points, 2);
  EXPECT_THROW(ReadMarkerFile(dir / "in.csv"), InputError);
  EXPECT_THROW(WriteMarkerFile(dir / "out.bvh", file), InputError);
}

TEST(MarkerFile, ViconPlugInGaitKeepsAnalogAndModelOutputs) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const MarkerFile file = ReadMarkerFile(path);
  EXPECT_FALSE(file.other_points.empty());  // the angles, forces, moments, powers
  const std::filesystem::path out = testing::TempDir() / "out.c3d";
  WriteMarkerFile(out, file);
  const C3dFile in = ReadC3d(path), back = ReadC3d(out);
  EXPECT_EQ(back.analog, in.analog);
  EXPECT_EQ(back.groups.size(), in.groups.size());
  for (size_t i = 0; i < in.points.size(); ++i) {
    EXPECT_EQ(back.points[i].residual >= 0.0f, in.points[i].residual >= 0.0f) << i;
    if (in.points[i].Valid()) {
      EXPECT_NEAR(back.points[i].x, in.points[i].x, 1e-3) << i;
    }
  }
}

}  // namespace
}  // namespace hamilton
