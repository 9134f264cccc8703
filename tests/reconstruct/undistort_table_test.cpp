#include "reconstruct/undistort_table.h"

#include <cmath>

#include <gtest/gtest.h>

#include "reconstruct/undistort.h"
#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

// The table's result against the camera's own inversion over the image and beyond, in pixels of
// normalised difference (fx times the difference): to 1e-9 px, NaN where UndistortCentroids gives
// NaN.
void ExpectAgreesWithCamera(const Camera& camera) {
  const UndistortTable table(camera);
  double worst_px = 0.0;
  int compared = 0;
  for (double y = -80.0; y < camera.height + 80.0; y += 7.3)
    for (double x = -80.0; x < camera.width + 80.0; x += 7.3) {
      const Eigen::Vector2d pixel(x, y);
      const Eigen::Vector2d fast = table.Undistort(pixel);
      const ViewCentroids exact = UndistortCentroids(camera, {{pixel, 3.0}});
      const Eigen::Vector2d& reference = exact.normalized[0];
      ASSERT_EQ(fast.allFinite(), reference.allFinite()) << x << ", " << y;
      if (!fast.allFinite()) continue;
      worst_px = std::max(worst_px, camera.fx() * (fast - reference).cwiseAbs().maxCoeff());
      ++compared;
    }
  EXPECT_GT(compared, 20000);
  EXPECT_LT(worst_px, 1e-9);
}

TEST(UndistortTable, AgreesWithTheCameraForAMildLens) {
  ExpectAgreesWithCamera(testing::RingRig(1).cameras[0]);
}

TEST(UndistortTable, AgreesWithTheCameraForAStrongLens) {
  Rig rig = testing::RingRig(1);
  Camera camera = testing::LookAtCamera("webcam", Eigen::Vector3d(3, 0, 1), Eigen::Vector3d::Zero(),
                                        900.0, {-0.32, 0.12, 0.001, -0.0015, -0.02});
  ExpectAgreesWithCamera(camera);
}

TEST(UndistortTable, NonFinitePixelsGiveNaN) {
  const UndistortTable table(testing::RingRig(1).cameras[0]);
  EXPECT_FALSE(table.Undistort(Eigen::Vector2d(NAN, 3.0)).allFinite());
}

// RigUndistorter is UndistortFrame with the tables: the same pixels, normalised coordinates (to
// 1e-9 px) and rays, into a reused frame.
TEST(UndistortTable, RigUndistorterAgreesWithUndistortFrame) {
  const Rig rig = testing::RingRig(4);
  std::mt19937 rng(2);
  std::vector<Eigen::Vector3d> points;
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (int i = 0; i < 30; ++i) points.emplace_back(u(rng), u(rng), 1.0 + u(rng));
  const std::vector<std::vector<Centroid>> centroids =
      testing::ProjectPoints(rig, points, 0.2, 0.1, &rng, nullptr);
  std::vector<const std::vector<Centroid>*> lists;
  for (const auto& c : centroids) lists.push_back(&c);
  lists[2] = nullptr;  // a camera without centroids
  const FrameViews reference = UndistortFrame(rig, lists);
  const RigUndistorter undistorter(rig);
  FrameViews frame;
  for (int pass = 0; pass < 2; ++pass) {  // the second pass reuses the buffers
    undistorter.Undistort(lists, &frame);
    ASSERT_EQ(frame.views.size(), reference.views.size());
    for (size_t c = 0; c < frame.views.size(); ++c) {
      ASSERT_EQ(frame.views[c].size(), reference.views[c].size());
      for (int k = 0; k < frame.views[c].size(); ++k) {
        EXPECT_EQ(frame.views[c].pixels[k], reference.views[c].pixels[k]);
        EXPECT_LT(rig.cameras[c].fx() *
                      (frame.views[c].normalized[k] - reference.views[c].normalized[k]).norm(),
                  1e-9);
        EXPECT_LT((frame.views[c].rays_in_world[k] - reference.views[c].rays_in_world[k]).norm(),
                  1e-12);
      }
    }
  }
}

TEST(UndistortTable, OptionsAreChecked) {
  UndistortTableOptions options;
  EXPECT_EQ(options.Check(), "");
  options.cell_px = 0.0;
  EXPECT_NE(options.Check(), "");
  options = {};
  options.max_newton_steps = 0;
  EXPECT_NE(options.Check(), "");
}

}  // namespace
}  // namespace hamilton
