// Ghost points after correspondence: a point whose rays better points explain is dropped.
#include "reconstruct/ghost_filter.h"

#include <gtest/gtest.h>

#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

FramePoint Point(const Eigen::Vector3d& position, std::vector<int> cameras, double rms_px) {
  FramePoint p;
  p.position = position;
  p.rms_px = rms_px;
  for (int c : cameras) p.views.emplace_back(c, 0);
  return p;
}

// A point on camera c's ray through `marker`, `offset_m` beyond it: it projects onto the
// marker's centroid in camera c and elsewhere in every other camera.
Eigen::Vector3d OnRayBeyond(const Rig& rig, int c, const Eigen::Vector3d& marker, double offset_m) {
  const Eigen::Vector3d center = rig.cameras[c].CenterInWorld();
  return marker + offset_m * (marker - center).normalized();
}

TEST(GhostFilter, ATwoRayPointOnABetterPointsRayIsDropped) {
  const Rig rig = testing::RingRig(8);
  const Eigen::Vector3d marker(0.1, 0.2, 1.0);
  std::vector<FramePoint> points = {
      Point(OnRayBeyond(rig, 2, marker, 0.4), {2, 5}, 0.1),  // ghost: camera 2 sees the marker
      Point(marker, {0, 1, 2, 3, 4, 6}, 0.3),
      Point(Eigen::Vector3d(-0.5, 0.3, 1.2), {1, 5}, 0.2),  // a marker only two cameras see
  };
  EXPECT_EQ(DropGhostPoints(rig, {}, &points), 1);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0].num_views(), 6);
  EXPECT_EQ(points[1].num_views(), 2);
}

TEST(GhostFilter, ThreeRaysNeedTwoExplainedAndManyRaysAreNeverJudged) {
  const Rig rig = testing::RingRig(8);
  const Eigen::Vector3d a(0.1, 0.2, 1.0), b(-0.3, 0.1, 0.8);
  // A 3-ray point on camera 2's ray through a: one ray explained, two left.
  const Eigen::Vector3d on_a_ray = OnRayBeyond(rig, 2, a, 0.3);
  std::vector<FramePoint> points = {
      Point(a, {0, 1, 2, 3, 4}, 0.3), Point(b, {0, 1, 3, 4, 5, 6}, 0.3),
      Point(on_a_ray, {2, 6, 7}, 0.1),                        // one explained ray: kept
      Point(OnRayBeyond(rig, 3, a, 0.5), {3, 5, 6, 7}, 0.1),  // four rays: never judged
  };
  EXPECT_EQ(DropGhostPoints(rig, {}, &points), 0);
  EXPECT_EQ(points.size(), 4u);
  // A 3-ray point where a is (a duplicate from leftover centroids): every ray explained.
  std::vector<FramePoint> duplicate = {Point(a, {0, 1, 2, 3, 4}, 0.3), Point(a, {2, 3, 7}, 0.1)};
  EXPECT_EQ(DropGhostPoints(rig, {}, &duplicate), 1);
}

// With the rig's geometry computed once the same points are dropped, the others kept in order.
TEST(GhostFilter, RigGeometryGivesTheSamePoints) {
  const Rig rig = testing::RingRig(8);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  const Eigen::Vector3d a(0.1, 0.2, 1.0), b(-0.3, 0.1, 0.8);
  const std::vector<FramePoint> points = {
      Point(OnRayBeyond(rig, 2, a, 0.4), {2, 5}, 0.1),  // a ghost
      Point(a, {0, 1, 2, 3, 4, 6}, 0.3),
      Point(a, {2, 3, 7}, 0.1),  // a duplicate: dropped
      Point(b, {0, 1, 3, 4, 5, 6}, 0.3),
      Point(OnRayBeyond(rig, 2, a, 0.3), {2, 6, 7}, 0.1),  // one explained ray: kept
  };
  std::vector<FramePoint> plain = points, with_geometry = points;
  const int dropped = DropGhostPoints(rig, {}, &plain);
  EXPECT_EQ(dropped, 2);
  EXPECT_EQ(DropGhostPoints(rig, geometry, {}, &with_geometry), dropped);
  ASSERT_EQ(with_geometry.size(), plain.size());
  for (size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(with_geometry[i].views, plain[i].views);
    EXPECT_EQ(with_geometry[i].position, plain[i].position);
  }
}

TEST(GhostFilter, DisabledKeepsEverythingAndOptionsAreChecked) {
  const Rig rig = testing::RingRig(8);
  const Eigen::Vector3d marker(0.1, 0.2, 1.0);
  std::vector<FramePoint> points = {Point(OnRayBeyond(rig, 2, marker, 0.4), {2, 5}, 0.1),
                                    Point(marker, {0, 1, 2, 3, 4, 6}, 0.3)};
  GhostFilterOptions options;
  options.enabled = false;
  EXPECT_EQ(DropGhostPoints(rig, options, &points), 0);
  EXPECT_EQ(points.size(), 2u);
  options.explained_radius_px = 0.0;
  EXPECT_NE(options.Check(), "");
  options = {};
  options.max_judged_rays = 1;
  EXPECT_NE(options.Check(), "");
}

}  // namespace
}  // namespace hamilton
