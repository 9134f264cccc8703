#include "synthetic/camera_bumps.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/text_io.h"
#include "core/rotation/conversions.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(CameraBumps, TurnAboutTheCameraXAxisKeepsTheCentre) {
  const Rig rig = GenerateSyntheticRig({}, 3);
  const Rigid3d& before = rig.cameras[2].cam_from_world;
  const Rigid3d after = BumpedPose(before, 0.1);
  EXPECT_NEAR(AngularDistance(before.rotation, after.rotation), 0.1 * kDeg, 1e-12);
  EXPECT_LT((after.InverseTranslation() - before.InverseTranslation()).norm(), 1e-12);
  // The turn is about the camera's x axis: that axis (a row of R) stays where it was.
  EXPECT_LT((after.RotationMatrix().row(0) - before.RotationMatrix().row(0)).norm(), 1e-12);
  // Right-handed about x: the optical axis (third row) tilts towards -y of the camera, so a point
  // on the optical axis moves up the image (smaller y) by f tan(0.1 deg).
  const Eigen::Vector3d on_axis =
      before.InverseTranslation() + 4.0 * before.RotationMatrix().row(2).transpose();
  Camera camera = rig.cameras[2];
  const Eigen::Vector2d pixel_before = *camera.Project(on_axis);
  camera.cam_from_world = after;
  const Eigen::Vector2d pixel_after = *camera.Project(on_axis);
  EXPECT_NEAR(pixel_after.y() - pixel_before.y(), -camera.fy() * std::tan(0.1 * kDeg), 0.01);
}

TEST(CameraBumps, LaterBumpsCompose) {
  const Rig rig = GenerateSyntheticRig({}, 3);
  const std::vector<CameraBump> bumps = {{1, 50, 0.2}, {1, 10, 0.1}, {0, 30, -0.05}};
  EXPECT_EQ(CheckCameraBumps(bumps, 8), "");
  const Rigid3d& start = rig.cameras[1].cam_from_world;
  EXPECT_LT(AngularDistance(PoseAtFrame(rig, bumps, 1, 9).rotation, start.rotation), 1e-15);
  EXPECT_NEAR(AngularDistance(PoseAtFrame(rig, bumps, 1, 10).rotation, start.rotation), 0.1 * kDeg,
              1e-12);
  EXPECT_NEAR(AngularDistance(PoseAtFrame(rig, bumps, 1, 80).rotation, start.rotation), 0.3 * kDeg,
              1e-12);
  const std::vector<RigChange> changes = TrueRigChanges(rig, bumps);
  ASSERT_EQ(changes.size(), 3u);
  EXPECT_EQ(changes[0].camera, rig.cameras[1].name);  // frame order
  EXPECT_EQ(changes[0].from_frame, 10);
  EXPECT_EQ(changes[1].camera, rig.cameras[0].name);
  EXPECT_EQ(changes[2].from_frame, 50);
  EXPECT_LT(
      AngularDistance(changes[2].cam_from_world.rotation, PoseAtFrame(rig, bumps, 1, 50).rotation),
      1e-15);
  EXPECT_NE(CheckCameraBumps({{8, 0, 0.1}}, 8), "");
  EXPECT_NE(CheckCameraBumps({{0, -1, 0.1}}), "");
  EXPECT_NE(CheckCameraBumps({{0, 0, 45.0}}), "");
}

// A knocked lens: fx and fy scaled from the bump on (composing), the principal point and the
// distortion kept; the true change carries the intrinsics only while they differ from the rig's.
TEST(CameraBumps, AFocalChangeScalesTheFocalLengths) {
  const Rig rig = GenerateSyntheticRig({}, 3);
  const std::vector<CameraBump> bumps = {{1, 10, 0.1, 0.5}, {1, 50, 0.2, 1.0}, {0, 30, 0.1}};
  EXPECT_EQ(CheckCameraBumps(bumps, 3), "");
  const Camera& start = rig.cameras[1];
  EXPECT_EQ(CameraAtFrame(rig, bumps, 1, 9).intrinsics, start.intrinsics);
  const Camera after = CameraAtFrame(rig, bumps, 1, 60);
  EXPECT_NEAR(after.fx(), start.fx() * 1.005 * 1.01, 1e-9);
  EXPECT_NEAR(after.fy(), start.fy() * 1.005 * 1.01, 1e-9);
  EXPECT_EQ(after.cx(), start.cx());
  EXPECT_EQ(after.intrinsics[kK1], start.intrinsics[kK1]);
  EXPECT_LT(AngularDistance(after.cam_from_world.rotation, PoseAtFrame(rig, bumps, 1, 60).rotation),
            1e-15);
  const std::vector<RigChange> changes = TrueRigChanges(rig, bumps);
  ASSERT_EQ(changes.size(), 3u);
  ASSERT_TRUE(changes[0].lens.has_value());
  EXPECT_NEAR(changes[0].lens->intrinsics[kFx], start.fx() * 1.005, 1e-9);
  EXPECT_FALSE(changes[1].lens.has_value());  // camera 0: a pure turn
  ASSERT_TRUE(changes[2].lens.has_value());
  EXPECT_EQ(changes[2].lens->intrinsics, after.intrinsics);
  EXPECT_NE(CheckCameraBumps({{0, 0, 0.1, 20.0}}), "");
}

TEST(CameraBumps, ParsesTheFlag) {
  const Rig rig = GenerateSyntheticRig({}, 3);
  const CameraBump named = ParseCameraBump("cam_03:1.0:0.1", rig, 240.0, 480);
  EXPECT_EQ(named.camera, 2);
  EXPECT_EQ(named.from_frame, 240);
  EXPECT_DOUBLE_EQ(named.degrees, 0.1);
  const CameraBump numbered = ParseCameraBump("8:0.501:-0.2", rig, 240.0, 480);
  EXPECT_EQ(numbered.camera, 7);
  EXPECT_EQ(numbered.from_frame, 121);  // the first frame at or after 0.501 s
  EXPECT_EQ(numbered.focal_percent, 0.0);
  const CameraBump lens = ParseCameraBump("cam_02:1.0:0.5:-0.25", rig, 240.0, 480);
  EXPECT_EQ(lens.camera, 1);
  EXPECT_DOUBLE_EQ(lens.degrees, 0.5);
  EXPECT_DOUBLE_EQ(lens.focal_percent, -0.25);
  for (const char* bad : {"cam_03:1.0", "cam_99:1.0:0.1", "0:1.0:0.1", "cam_03:-1:0.1",
                          "cam_03:2.0:0.1", "cam_03:1.0:x", "cam_03:1.0:20", "a:b:c:d",
                          "cam_03:1.0:0.1:x", "cam_03:1.0:0.1:15", "cam_03:1.0:0.1:0.5:1"}) {
    try {
      ParseCameraBump(bad, rig, 240.0, 480);
      ADD_FAILURE() << bad << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--bump"), std::string::npos) << e.what();
    }
  }
}

// The capture sees the bumped pose from the bump's frame on and the same centroids before it;
// truth/bumps.toml records it, the rig (truth/rig.toml) does not.
TEST(CameraBumps, CaptureAndTruthOfABumpedSession) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.duration_s = 0.25;
  const SyntheticSession plain = GenerateSyntheticSession(options);
  options.capture.bumps = {{2, 15, 0.1}};
  const SyntheticSession bumped = GenerateSyntheticSession(options);
  const CameraCentroids& a = plain.capture.centroids[2];
  const CameraCentroids& b = bumped.capture.centroids[2];
  ASSERT_EQ(a.frames.size(), b.frames.size());
  for (size_t f = 0; f < a.frames.size(); ++f) {
    ASSERT_EQ(a.frames[f].size(), b.frames[f].size()) << f;  // a 0.1 deg nod keeps the markers
    double moved = 0.0;
    for (size_t k = 0; k < a.frames[f].size(); ++k)
      moved = std::max(moved, (a.frames[f][k].pixel - b.frames[f][k].pixel).norm());
    if (f < 15) {
      EXPECT_EQ(moved, 0.0) << f;
    } else if (!a.frames[f].empty()) {
      // f tan(0.1 deg) ~ 2 px for f 1100-1250 px, give or take the lens and the position.
      EXPECT_GT(moved, 1.5) << f;
      EXPECT_LT(moved, 3.0) << f;
    }
  }
  // The other cameras' centroids are the same (the random streams draw the same numbers).
  for (size_t c = 0; c < plain.capture.centroids.size(); ++c) {
    if (c == 2) continue;
    for (size_t f = 0; f < a.frames.size(); ++f) {
      const std::vector<Centroid>& p = plain.capture.centroids[c].frames[f];
      const std::vector<Centroid>& q = bumped.capture.centroids[c].frames[f];
      ASSERT_EQ(p.size(), q.size());
      for (size_t k = 0; k < p.size(); ++k) EXPECT_EQ(p[k].pixel, q[k].pixel);
    }
  }
  const std::filesystem::path dir = testing::TempDir() / "bumped";
  WriteSyntheticSession(bumped, dir);
  const std::vector<RigChange> truth = ReadRigChangesToml(dir / "truth" / "bumps.toml");
  ASSERT_EQ(truth.size(), 1u);
  EXPECT_EQ(truth[0].camera, bumped.rig.cameras[2].name);
  EXPECT_EQ(truth[0].from_frame, 15);
  EXPECT_NEAR(
      AngularDistance(truth[0].cam_from_world.rotation,
                      ReadRigToml(dir / "truth" / "rig.toml").cameras[2].cam_from_world.rotation),
      0.1 * kDeg, 1e-9);
  WriteSyntheticSession(plain, dir);
  EXPECT_TRUE(ReadRigChangesToml(dir / "truth" / "bumps.toml").empty());
}

}  // namespace
}  // namespace hamilton
