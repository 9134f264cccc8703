#include "reconstruct/leave_one_out.h"

#include <algorithm>
#include <optional>
#include <random>

#include <gtest/gtest.h>

#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

// The residuals by their definition, for the points as found (retriangulate false): every camera
// with centroids, of every point with two views besides that camera's, its own view or else
// UnambiguousNearest's centroid near camera.Project of the point.
std::vector<std::vector<LeaveOneOutSample>> ByDefinition(
    const Rig& rig, int frame, const std::vector<std::vector<Centroid>>& centroids,
    const std::vector<FramePoint>& points, const LeaveOneOutOptions& options) {
  std::vector<std::vector<LeaveOneOutSample>> samples(rig.cameras.size());
  for (const FramePoint& point : points)
    for (size_t c = 0; c < rig.cameras.size(); ++c) {
      if (centroids[c].empty()) continue;
      int own = -1;
      for (const auto& [camera, k] : point.views)
        if (camera == static_cast<int>(c)) own = k;
      if (point.num_views() - (own >= 0 ? 1 : 0) < 2) continue;
      const std::optional<Eigen::Vector2d> projected =
          rig.cameras[c].Project(point.position, options.triangulation.min_depth_m);
      if (!projected || !rig.cameras[c].InImage(*projected)) continue;
      const int k = own >= 0
                        ? own
                        : UnambiguousNearest(centroids[c], *projected, options.search_radius_px,
                                             options.ambiguity_ratio);
      if (k < 0) continue;
      samples[c].push_back(
          {frame, point.position, centroids[c][k].pixel, centroids[c][k].pixel - *projected});
    }
  return samples;
}

// A frame of `count` markers in the capture volume seen by a ring of cameras (0.2 px noise, 30 %
// of the views missing), a few stray blobs per camera, and the points as a correspondence would
// give them: each with its views but one in a third of the points (a camera that has the centroid
// but lost the view), at the true position moved by up to a millimetre.
struct Frame {
  std::vector<std::vector<Centroid>> centroids;
  std::vector<FramePoint> points;
};

Frame MakeFrame(const Rig& rig, int count, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(-0.9, 0.9), mm(-1e-3, 1e-3), unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> truth_points;
  for (int i = 0; i < count; ++i) truth_points.emplace_back(u(*rng), u(*rng), 1.0 + u(*rng));
  Frame frame;
  std::vector<std::vector<int>> truth;
  frame.centroids = testing::ProjectPoints(rig, truth_points, 0.2, 0.3, rng, &truth);
  for (size_t c = 0; c < rig.cameras.size(); ++c)
    for (int s = 0; s < 3; ++s) {
      Centroid stray;
      stray.pixel =
          Eigen::Vector2d(unit(*rng) * rig.cameras[c].width, unit(*rng) * rig.cameras[c].height);
      frame.centroids[c].push_back(stray);
    }
  for (int i = 0; i < count; ++i) {
    FramePoint point;
    point.position = truth_points[i] + Eigen::Vector3d(mm(*rng), mm(*rng), mm(*rng));
    for (size_t c = 0; c < rig.cameras.size(); ++c)
      for (size_t k = 0; k < truth[c].size(); ++k)
        if (truth[c][k] == i) point.views.emplace_back(static_cast<int>(c), static_cast<int>(k));
    if (point.num_views() > 2 && unit(*rng) < 1.0 / 3.0) point.views.erase(point.views.begin());
    frame.points.push_back(point);
  }
  return frame;
}

// The buffered call (a centroid index per camera that skips the scans, the rotations as matrices)
// gives the definition's samples over many random frames, the buffers reused: the same frames,
// points and observed centroids, and residuals to rounding. The bound: a rotation by a matrix and
// by a quaternion each round to a few eps of |p| (p within 10 m of the camera, so about 1e-14 m
// apart); the pixel moves by f / z (1 + |x|^2) times that, under 2 f / z with z > 1 m:
// 2 * 1200 * 1e-14 ~ 3e-11 px.
TEST(LeaveOneOut, BufferedResidualsAreTheDefinitions) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(5);
  LeaveOneOutOptions options;
  options.retriangulate = false;
  LeaveOneOutBuffers buffers;
  std::vector<std::vector<LeaveOneOutSample>> samples;
  long compared = 0, searched = 0;
  double worst_px = 0.0;
  for (int f = 0; f < 200; ++f) {
    const Frame frame = MakeFrame(rig, 40, &rng);
    std::vector<const std::vector<Centroid>*> lists;
    for (const auto& c : frame.centroids) lists.push_back(&c);
    LeaveOneOutResiduals(rig, f, lists, frame.points, options, -1, &buffers, &samples);
    const auto expected = ByDefinition(rig, f, frame.centroids, frame.points, options);
    ASSERT_EQ(samples.size(), expected.size());
    for (size_t c = 0; c < samples.size(); ++c) {
      ASSERT_EQ(samples[c].size(), expected[c].size()) << "frame " << f << " camera " << c;
      for (size_t i = 0; i < samples[c].size(); ++i) {
        EXPECT_EQ(samples[c][i].frame, f);
        EXPECT_EQ(samples[c][i].point_in_world, expected[c][i].point_in_world);
        EXPECT_EQ(samples[c][i].observed_px, expected[c][i].observed_px);
        worst_px = std::max(
            worst_px,
            (samples[c][i].residual_px - expected[c][i].residual_px).cwiseAbs().maxCoeff());
        ++compared;
      }
    }
    for (const FramePoint& point : frame.points) searched += 8 - point.num_views();
  }
  EXPECT_GT(compared, 20000);
  EXPECT_GT(searched, 10000);  // the unambiguous search ran often
  EXPECT_LT(worst_px, 3e-11);
}

// A centroid just inside the search radius of a projection is found through the index, one just
// outside is not (the index's hair of 1e-9 relative does not let it in: the scan decides), and
// only_camera and the unbuffered call give the same samples.
TEST(LeaveOneOut, SearchRadiusBoundaryThroughTheIndex) {
  const Rig rig = testing::RingRig(3);
  const Eigen::Vector3d point_in_world(0.1, -0.2, 1.1);
  LeaveOneOutOptions options;
  options.retriangulate = false;
  const double r = options.search_radius_px;
  for (const double offset : {r - 1e-6, r + 1e-6}) {
    std::vector<std::vector<Centroid>> centroids(3);
    FramePoint point;
    point.position = point_in_world;
    for (int c = 0; c < 2; ++c) {
      centroids[c].push_back({*rig.cameras[c].Project(point_in_world), 3.0});
      point.views.emplace_back(c, 0);
    }
    const Eigen::Vector2d projected = *rig.cameras[2].Project(point_in_world);
    centroids[2].push_back({projected + Eigen::Vector2d(offset, 0.0), 3.0});
    centroids[2].push_back({projected + Eigen::Vector2d(0.0, 200.0), 3.0});  // far: unambiguous
    std::vector<const std::vector<Centroid>*> lists;
    for (const auto& c : centroids) lists.push_back(&c);
    const auto all = LeaveOneOutResiduals(rig, 0, lists, {point}, options);
    const auto only = LeaveOneOutResiduals(rig, 0, lists, {point}, options, 2);
    ASSERT_EQ(all[2].size(), offset < r ? 1u : 0u) << offset;
    ASSERT_EQ(only[2].size(), all[2].size());
    EXPECT_TRUE(only[0].empty());
    if (!all[2].empty()) {
      EXPECT_NEAR(all[2][0].residual_px.x(), offset, 1e-9);
    }
  }
}

}  // namespace
}  // namespace hamilton
