#include "report/scene.h"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.h"

#include "tests/report/report_testing.h"
#include "tests/testing.h"

namespace hamilton::report {
namespace {

TEST(SceneFromTrajectories, KeepsEverySampleInMetresAndResidualsInMillimetres) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const MarkerTrajectories markers =
      testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  const Scene scene = SceneFromTrajectories(markers);
  ASSERT_EQ(scene.marker_positions.size(), markers.positions.size() * 3);
  const size_t i = markers.Index(7, 3);
  EXPECT_FLOAT_EQ(scene.marker_positions[3 * i + 0], static_cast<float>(markers.positions[i].x()));
  EXPECT_FLOAT_EQ(scene.marker_positions[3 * i + 2], static_cast<float>(markers.positions[i].z()));
  EXPECT_FLOAT_EQ(scene.marker_residuals_mm[i], 0.5f);
  EXPECT_TRUE(std::isnan(scene.marker_positions[3 * markers.Index(12, 1)]));
  EXPECT_EQ(scene.marker_residuals_mm[markers.Index(12, 1)], -1.0f);
  EXPECT_EQ(scene.marker_residuals_mm[markers.Index(31, 2)], 0.0f);
}

TEST(AddSkeleton, ColoursMarkersBySegmentAndPlacesSegmentOrigins) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const JointsTake motion = testing::ReportMotion(skeleton);
  Scene scene = SceneFromTrajectories(testing::ReportMarkers(skeleton, motion));
  AddSkeletonModel(skeleton, &scene);
  EXPECT_EQ(scene.marker_segments, (std::vector<int>{0, 1, 2, 2, -1}));  // U001: none
  EXPECT_EQ(scene.segment_parents, (std::vector<int>{-1, 0, 1}));
  AddSkeletonMotion(skeleton, motion, "joints.csv", &scene);
  ASSERT_EQ(scene.segment_positions.size(), motion.poses.size() * 3 * 3);
  const int f = 40;
  const std::vector<Rigid3d> fk = ForwardKinematics(skeleton, motion.poses[f]);
  for (int s = 0; s < 3; ++s)
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(scene.segment_positions[(f * 3 + s) * 3 + k], fk[s].translation[k], 1e-6);
}

TEST(AddSkeleton, RefusesJointsOfAnotherSkeleton) {
  const Skeleton skeleton = testing::ReportSkeleton();
  JointsTake motion = testing::ReportMotion(skeleton);
  motion.segments[2] = "foot";
  Scene scene;
  AddSkeletonModel(skeleton, &scene);
  EXPECT_THROW(AddSkeletonMotion(skeleton, motion, "joints.csv", &scene), InputError);
}

TEST(AddCameras, CornersProjectToTheImageCorners) {
  const Rig rig = testing::ReportRig();
  Scene scene;
  AddCameras(rig, 0.3, &scene);
  ASSERT_EQ(scene.cameras.size(), 2u);
  const CameraGlyph& glyph = scene.cameras[0];
  const Eigen::Vector3d centre = rig.cameras[0].CenterInWorld();
  EXPECT_NEAR(glyph.center[1], centre.y(), 1e-6);
  const Camera& camera = rig.cameras[0];
  const Eigen::Vector3d corner(glyph.corners[2][0], glyph.corners[2][1], glyph.corners[2][2]);
  const Eigen::Vector3d in_cam = camera.cam_from_world * corner;
  EXPECT_NEAR(in_cam.z(), 0.3, 1e-6);
  // Undistorted pinhole projection of the bottom-right corner: the last pixel's far edge.
  EXPECT_NEAR(camera.fx() * in_cam.x() / in_cam.z() + camera.cx(), 1279.5, 1e-3);
  EXPECT_NEAR(camera.fy() * in_cam.y() / in_cam.z() + camera.cy(), 1023.5, 1e-3);
}

}  // namespace
}  // namespace hamilton::report
