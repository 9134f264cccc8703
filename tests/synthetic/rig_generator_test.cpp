#include "synthetic/rig_generator.h"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(SyntheticRig, EveryCameraSeesTheVolumeCentre) {
  SyntheticRigOptions options;
  const Rig rig = GenerateSyntheticRig(options, 1);
  ASSERT_EQ(rig.cameras.size(), 8u);
  for (const Camera& camera : rig.cameras) {
    const std::optional<Eigen::Vector2d> pixel = camera.Project(options.target_in_world);
    ASSERT_TRUE(pixel.has_value()) << camera.name;
    // Aimed at the centre within the jitter: close to the principal point.
    EXPECT_LT((*pixel - Eigen::Vector2d(camera.cx(), camera.cy())).norm(), 80.0) << camera.name;
    // The corners of a 2 m cube around the subject's path stay visible from most cameras; at
    // least the floor point below the centre and the head height above it are in view.
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0, 0, 1.9)}) {
      Eigen::Vector2d q;
      EXPECT_TRUE(ProjectsSafely(camera, camera.cam_from_world * p, &q)) << camera.name;
    }
    const Eigen::Vector3d center = camera.CenterInWorld();
    EXPECT_NEAR(std::hypot(center.x(), center.y()), options.ring_radius_m,
                options.radius_jitter_m + 1e-9);
    EXPECT_GE(center.z(), options.height_low_m - 1e-9);
    EXPECT_LE(center.z(), options.height_high_m + 1e-9);
    EXPECT_GE(camera.fx(), options.focal_min_px);
    EXPECT_LE(camera.fx(), options.focal_max_px);
    EXPECT_EQ(camera.fx(), camera.fy());
    EXPECT_LE(camera.intrinsics[kK1], options.k1_max);
    EXPECT_GE(camera.intrinsics[kK1], options.k1_min);
    EXPECT_EQ(camera.num_distortion, 5);
    EXPECT_EQ(camera.width, 1280);
    EXPECT_EQ(camera.height, 1024);
    // Image y points down in the world: a point above the centre projects above it.
    const Eigen::Vector2d above =
        *camera.Project(options.target_in_world + Eigen::Vector3d(0, 0, 0.5));
    EXPECT_LT(above.y(), pixel->y());
  }
}

TEST(SyntheticRig, LookAtIsARightHandedCameraFrame) {
  const Rigid3d cam_from_world = LookAt(Eigen::Vector3d(0, -4, 2), Eigen::Vector3d(0, 0, 1));
  const Eigen::Matrix3d R = cam_from_world.RotationMatrix();
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  EXPECT_MATRIX_NEAR(cam_from_world * Eigen::Vector3d(0, 0, 1),
                     Eigen::Vector3d(0, 0, std::sqrt(17.0)), 1e-12);
  // Looking along +Y, image x is world +X.
  EXPECT_GT(R.row(0).dot(Eigen::Vector3d::UnitX()), 0.99);
}

TEST(SyntheticRig, SeedDecidesEverything) {
  SyntheticRigOptions options;
  options.num_cameras = 4;
  const Rig a = GenerateSyntheticRig(options, 7), b = GenerateSyntheticRig(options, 7),
            c = GenerateSyntheticRig(options, 8);
  for (size_t i = 0; i < a.cameras.size(); ++i) {
    EXPECT_EQ(a.cameras[i].intrinsics, b.cameras[i].intrinsics);
    EXPECT_EQ(a.cameras[i].cam_from_world.translation, b.cameras[i].cam_from_world.translation);
    EXPECT_NE(a.cameras[i].intrinsics, c.cameras[i].intrinsics);
  }
  EXPECT_EQ(a.cameras[0].name, "cam_01");
  EXPECT_EQ(a.cameras[3].name, "cam_04");
}

TEST(SyntheticRig, OptionsAreChecked) {
  SyntheticRigOptions options;
  EXPECT_EQ(options.Check(), "");
  options.num_cameras = 1;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(GenerateSyntheticRig(options, 1), std::invalid_argument);
  options = {};
  options.focal_min_px = 2000;
  EXPECT_NE(options.Check(), "");
}

TEST(SyntheticRig, PointsFarOutsideTheFieldOfViewAreNotFoldedIn) {
  SyntheticRigOptions options;
  options.k1_min = options.k1_max = -0.1;
  options.k2_max = 0.0;
  const Camera camera = GenerateSyntheticRig(options, 3).cameras[0];
  Eigen::Vector2d pixel;
  // 70 degrees off axis: the polynomial might land inside the image; ProjectsSafely refuses.
  const Eigen::Vector3d far_off(std::tan(70.0 * M_PI / 180.0), 0.0, 1.0);
  EXPECT_FALSE(ProjectsSafely(camera, far_off, &pixel));
  EXPECT_TRUE(ProjectsSafely(camera, Eigen::Vector3d(0.1, 0.1, 1.0), &pixel));
}

}  // namespace
}  // namespace hamilton
