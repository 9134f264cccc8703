// Ghost points after correspondence: a point whose rays better points explain is dropped.
#include "reconstruct/ghost_filter.h"

#include <algorithm>
#include <random>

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

// The filter by its definition: every point judged in order, best first, against the kept points
// before it. The filter judges only the points of few rays; it must drop the same points.
std::vector<char> DroppedByDefinition(const Rig& rig, const GhostFilterOptions& options,
                                      const std::vector<FramePoint>& points) {
  const auto better = [](const FramePoint& q, const FramePoint& p) {
    if (q.num_views() != p.num_views()) return q.num_views() > p.num_views();
    return q.rms_px < p.rms_px;
  };
  const auto explains = [&](int camera, const FramePoint& q, const FramePoint& p) {
    const Eigen::Vector3d center = rig.cameras[camera].CenterInWorld();
    const Eigen::Vector3d ray = (p.position - center).normalized();
    const double depth = (q.position - center).dot(ray);
    if (!(depth > 0.0)) return false;
    const double off_ray_m = (q.position - center - depth * ray).norm();
    return off_ray_m * rig.cameras[camera].fx() / depth <= options.explained_radius_px;
  };
  std::vector<int> order(points.size());
  for (size_t i = 0; i < points.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return better(points[a], points[b]); });
  std::vector<char> dropped(points.size(), 0);
  std::vector<int> kept;
  for (int i : order) {
    const FramePoint& p = points[i];
    int unexplained = 0;
    for (const auto& [camera, centroid] : p.views) {
      bool explained = false;
      for (int k : kept) explained |= better(points[k], p) && explains(camera, points[k], p);
      unexplained += explained ? 0 : 1;
    }
    dropped[i] = p.num_views() <= options.max_judged_rays && unexplained < 2;
    if (!dropped[i]) kept.push_back(i);
  }
  return dropped;
}

// Random frames of markers, ghosts on their rays (two to four rays, some explained by more than
// one marker), duplicates and strays, with tied RMS errors: the filter drops exactly what the
// definition drops and keeps the others in their order.
TEST(GhostFilter, DropsWhatTheDefinitionDropsOnRandomFrames) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> camera(0, 7), rays(2, 5), tenths(1, 4);
  long total_dropped = 0;
  for (int frame = 0; frame < 400; ++frame) {
    std::vector<FramePoint> points;
    std::vector<Eigen::Vector3d> markers;
    for (int m = 0; m < 6; ++m) {
      markers.emplace_back(0.5 * unit(rng), 0.5 * unit(rng), 1.0 + 0.3 * unit(rng));
      std::vector<int> cameras;
      for (int c = 0; c < 8; ++c)
        if (unit(rng) < 0.5 || c < rays(rng)) cameras.push_back(c);
      points.push_back(Point(markers.back(), cameras, 0.1 * tenths(rng)));
    }
    for (int g = 0; g < 8; ++g) {
      const Eigen::Vector3d& marker = markers[g % markers.size()];
      std::vector<int> cameras;  // two to five distinct cameras (3 and 8 are coprime)
      const int first = camera(rng), count = rays(rng);
      for (int r = 0; r < count; ++r) cameras.push_back((first + 3 * r) % 8);
      std::sort(cameras.begin(), cameras.end());
      // On one camera's ray through the marker (explained there), or the marker itself (a
      // duplicate: explained in every camera), or a stray point.
      const int kind = g % 3;
      const Eigen::Vector3d position =
          kind == 0   ? OnRayBeyond(rig, cameras.front(), marker, 0.4 * unit(rng))
          : kind == 1 ? marker
                      : Eigen::Vector3d(0.5 * unit(rng), 0.5 * unit(rng), 1.0);
      points.push_back(Point(position, cameras, 0.1 * tenths(rng)));
    }
    std::shuffle(points.begin(), points.end(), rng);
    GhostFilterOptions options;
    options.max_judged_rays = 2 + frame % 3;
    const std::vector<char> expected = DroppedByDefinition(rig, options, points);
    std::vector<FramePoint> filtered = points;
    const int dropped = DropGhostPoints(rig, options, &filtered);
    ASSERT_EQ(dropped, std::count(expected.begin(), expected.end(), 1)) << "frame " << frame;
    size_t out = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      if (expected[i]) continue;
      ASSERT_LT(out, filtered.size());
      EXPECT_EQ(filtered[out].position, points[i].position) << "frame " << frame;
      EXPECT_EQ(filtered[out++].views, points[i].views) << "frame " << frame;
    }
    total_dropped += dropped;
  }
  // The frames exercise the filter: many points dropped, many judged points kept.
  EXPECT_GT(total_dropped, 400);
  EXPECT_LT(total_dropped, 400 * 8);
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
