#include "report/capture_volume.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace hamilton::report {
namespace {

// A camera at `centre` looking at `target` (z forward, y down in the image), 90 deg field of view
// across its 1000 x 1000 image, no distortion.
Camera LookingAt(const std::string& name, const Eigen::Vector3d& centre,
                 const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d cam_from_world;
  cam_from_world << x.transpose(), y.transpose(), z.transpose();
  const Eigen::Quaterniond q(cam_from_world);
  Eigen::Matrix3d K;
  K << 500, 0, 499.5, 0, 500, 499.5, 0, 0, 1;
  return MakeCamera(name, 1000, 1000, K, {}, Rigid3d(q, -(q * centre)));
}

// Four cameras in the corners of a 6 x 6 m stage, 3 m high, looking at the middle of the floor.
Rig FourCornerRig() {
  Rig rig;
  const Eigen::Vector3d target(0, 0, 0.5);
  int i = 0;
  for (double sx : {-3.0, 3.0})
    for (double sy : {-3.0, 3.0})
      rig.cameras.push_back(LookingAt("cam_" + std::to_string(++i), {sx, sy, 3.0}, target));
  return rig;
}

TEST(CaptureVolume, IsWhereEnoughCamerasLookAndInsideTheStage) {
  const Rig rig = FourCornerRig();
  const CaptureVolume volume = FindCaptureVolume(rig, {.min_cameras = 3});
  ASSERT_FALSE(volume.empty());
  // The middle of the stage, which every camera looks at, is inside; the box lies within the
  // cameras' footprint and between the floor and the cameras.
  for (int i = 0; i < 3; ++i) {
    EXPECT_LE(volume.min[i], i < 2 ? 0.0 : 0.5) << i;
    EXPECT_GE(volume.max[i], i < 2 ? 0.0 : 0.5) << i;
  }
  EXPECT_GE(volume.min.x(), -3.0 - 1e-9);
  EXPECT_LE(volume.max.y(), 3.0 + 1e-9);
  EXPECT_GE(volume.min.z(), -1e-9);
  EXPECT_LE(volume.max.z(), 3.0 + 1e-9);
  EXPECT_NEAR(volume.volume_m3, volume.voxels * std::pow(volume.voxel_m, 3), 1e-9);
  // Fewer cameras needed: more volume; all four: less; a fifth would be more than the rig has.
  EXPECT_GT(FindCaptureVolume(rig, {.min_cameras = 2}).voxels, volume.voxels);
  EXPECT_LT(FindCaptureVolume(rig, {.min_cameras = 4}).voxels, volume.voxels);
  EXPECT_TRUE(FindCaptureVolume(rig, {.min_cameras = 5}).empty());
}

TEST(CaptureVolume, PointsBehindACameraAreNotSeen) {
  Rig rig = FourCornerRig();
  // Turn every camera away from the stage: nothing is seen.
  for (Camera& c : rig.cameras)
    c = LookingAt(c.name, c.CenterInWorld(), 2.0 * c.CenterInWorld() - Eigen::Vector3d(0, 0, 0.5));
  EXPECT_TRUE(FindCaptureVolume(rig, {.min_cameras = 1}).empty());
}

TEST(CaptureVolume, CoarsensTheGridToStayWithinMaxVoxels) {
  const CaptureVolume volume =
      FindCaptureVolume(FourCornerRig(), {.min_cameras = 3, .voxel_m = 0.01, .max_voxels = 5000});
  EXPECT_GT(volume.voxel_m, 0.01);
  EXPECT_LE(volume.voxels, 5000);
  EXPECT_THROW(FindCaptureVolume(FourCornerRig(), {.min_cameras = 0}), std::invalid_argument);
}

TEST(CaptureVolume, NoteStatesVolumeAndBox) {
  CaptureVolume volume;
  volume.voxels = 1000;
  volume.voxel_m = 0.1;
  volume.volume_m3 = 1.0;
  volume.min = Eigen::Vector3d(-0.5, -0.5, 0.0);
  volume.max = Eigen::Vector3d(0.5, 0.5, 1.0);
  EXPECT_EQ(CaptureVolumeNote(volume, 3),
            "Capture volume (seen by >= 3 cameras): 1.0 m3; x -0.5..0.5 m, y -0.5..0.5 m, z "
            "0.0..1.0 m (0.10 m voxels); drawn as a box in the 3D view.");
  EXPECT_EQ(CaptureVolumeNote(CaptureVolume{}, 2), "Capture volume (seen by >= 2 cameras): none.");
}

}  // namespace
}  // namespace hamilton::report
