#include "reconstruct/correspondence.h"

#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "reconstruct/undistort.h"
#include "tests/reconstruct/reconstruct_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// A body-sized cloud of markers at least `spacing` apart.
std::vector<Eigen::Vector3d> MarkerCloud(int n, double spacing, std::mt19937* rng) {
  std::uniform_real_distribution<double> x(-0.5, 0.5), z(0.05, 1.8);
  std::vector<Eigen::Vector3d> points;
  while (static_cast<int>(points.size()) < n) {
    const Eigen::Vector3d p(x(*rng), 0.6 * x(*rng), z(*rng));
    if (std::all_of(points.begin(), points.end(),
                    [&](const Eigen::Vector3d& q) { return (p - q).norm() >= spacing; }))
      points.push_back(p);
  }
  return points;
}

FrameViews Undistort(const Rig& rig, const std::vector<std::vector<Centroid>>& centroids) {
  std::vector<const std::vector<Centroid>*> views;
  for (const auto& c : centroids) views.push_back(&c);
  return UndistortFrame(rig, views);
}

// How many cameras see each point (after dropout), from the centroid truth.
std::vector<int> ViewCounts(const std::vector<std::vector<int>>& truth, int n) {
  std::vector<int> counts(n, 0);
  for (const auto& camera : truth)
    for (int i : camera)
      if (i >= 0) ++counts[i];
  return counts;
}

struct Outcome {
  int recovered = 0;         // true points seen by >= 2 cameras found within 3 mm
  int expected = 0;          // true points seen by >= 2 cameras
  int false_points = 0;      // returned points farther than 5 mm from every true point
  int false_multi_view = 0;  // the same, among points seen by three cameras or more
  int wrong_views = 0;       // views of returned points that belong to another point (or a ghost)
  double max_error_m = 0.0;  // over points whose views are all right
};

Outcome Compare(const std::vector<FramePoint>& found, const std::vector<Eigen::Vector3d>& points,
                const std::vector<std::vector<int>>& truth) {
  Outcome o;
  const std::vector<int> counts = ViewCounts(truth, static_cast<int>(points.size()));
  std::vector<char> hit(points.size(), 0);
  for (const FramePoint& p : found) {
    int nearest = -1;
    double best = 0.005;
    for (size_t i = 0; i < points.size(); ++i) {
      const double d = (p.position - points[i]).norm();
      if (d < best) {
        best = d;
        nearest = static_cast<int>(i);
      }
    }
    if (nearest < 0) {
      ++o.false_points;
      if (p.num_views() >= 3) ++o.false_multi_view;
      continue;
    }
    if (best < 0.003) hit[nearest] = 1;
    bool clean = true;
    for (const auto& [c, k] : p.views)
      if (truth[c][k] != nearest) {
        ++o.wrong_views;
        clean = false;
      }
    // A merged centroid biases its point by up to half the merge: only clean points count here.
    if (clean) o.max_error_m = std::max(o.max_error_m, best);
  }
  for (size_t i = 0; i < points.size(); ++i)
    if (counts[i] >= 2) {
      ++o.expected;
      o.recovered += hit[i];
    }
  return o;
}

TEST(Correspondence, RecoversEveryPointWithoutFalseOnes) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<Eigen::Vector3d> points = MarkerCloud(40, 0.04, &rng);
    std::vector<std::vector<int>> truth;
    std::vector<std::vector<Centroid>> centroids =
        testing::ProjectPoints(rig, points, 0.2, 0.1, &rng, &truth);
    const std::vector<FramePoint> found = FindCorrespondences(rig, Undistort(rig, centroids));
    const Outcome o = Compare(found, points, truth);
    EXPECT_EQ(o.recovered, o.expected) << "trial " << trial;
    EXPECT_EQ(o.false_points, 0) << "trial " << trial;
    EXPECT_EQ(o.wrong_views, 0) << "trial " << trial;
    EXPECT_LT(o.max_error_m, 0.003) << "trial " << trial;
    for (const FramePoint& p : found) EXPECT_LT(p.rms_px, 1.0);
  }
}

TEST(Correspondence, EachCentroidServesOneMarker) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(12);
  const std::vector<Eigen::Vector3d> points = MarkerCloud(40, 0.03, &rng);
  std::vector<std::vector<Centroid>> centroids =
      testing::ProjectPoints(rig, points, 0.2, 0.0, &rng, nullptr);
  const std::vector<FramePoint> found = FindCorrespondences(rig, Undistort(rig, centroids));
  std::vector<std::vector<int>> uses(rig.cameras.size());
  for (size_t c = 0; c < rig.cameras.size(); ++c) uses[c].assign(centroids[c].size(), 0);
  for (const FramePoint& p : found)
    for (const auto& [c, k] : p.views) ++uses[c][k];
  for (const auto& camera : uses)
    for (int n : camera) EXPECT_LE(n, 1);
  EXPECT_EQ(found.size(), points.size());
}

// Ghost centroids (reflections: random pixels) and merged centroids (two markers close in one
// image reported as one blob at their midpoint) must not produce false points seen by three
// cameras or more. Two chance rays can always cross: a few two-view ghosts per frame remain, and
// tracking drops them (they do not persist over frames).
TEST(Correspondence, GhostsAndMergedCentroids) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> px(0.0, 1279.0), py(0.0, 1023.0);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<Eigen::Vector3d> points = MarkerCloud(38, 0.04, &rng);
    // A close pair: merges in the cameras that see them nearly aligned.
    points.push_back(Eigen::Vector3d(0.1, 0.1, 1.0));
    points.push_back(Eigen::Vector3d(0.1, 0.125, 1.0));
    std::vector<std::vector<int>> truth;
    std::vector<std::vector<Centroid>> centroids =
        testing::ProjectPoints(rig, points, 0.2, 0.1, &rng, &truth);
    for (size_t c = 0; c < rig.cameras.size(); ++c) {
      // Merge centroids closer than 3 px (as a blob detector would).
      for (size_t i = 0; i < centroids[c].size(); ++i)
        for (size_t j = i + 1; j < centroids[c].size(); ++j)
          if ((centroids[c][i].pixel - centroids[c][j].pixel).norm() < 3.0) {
            centroids[c][i].pixel = 0.5 * (centroids[c][i].pixel + centroids[c][j].pixel);
            truth[c][i] = -1;
            centroids[c].erase(centroids[c].begin() + j);
            truth[c].erase(truth[c].begin() + j);
            --j;
          }
      for (int g = 0; g < 4; ++g) {
        centroids[c].push_back({Eigen::Vector2d(px(rng), py(rng)), 3.0});
        truth[c].push_back(-2);
      }
    }
    const std::vector<FramePoint> found = FindCorrespondences(rig, Undistort(rig, centroids));
    const Outcome o = Compare(found, points, truth);
    EXPECT_EQ(o.false_multi_view, 0) << "trial " << trial;
    EXPECT_LE(o.false_points, 4) << "trial " << trial;
    EXPECT_GE(o.recovered, o.expected - 1) << "trial " << trial;
    EXPECT_LT(o.max_error_m, 0.003) << "trial " << trial;
  }
}

// One FullMatcher over frames of different sizes (its buffers grow and shrink) gives every frame
// exactly what a fresh FindCorrespondences gives.
TEST(Correspondence, ReusedFullMatcherGivesTheSamePoints) {
  const Rig rig = testing::RingRig(8);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> px(0.0, 1279.0), py(0.0, 1023.0);
  FullMatcher matcher;
  for (int frame = 0; frame < 8; ++frame) {
    const std::vector<Eigen::Vector3d> points = MarkerCloud(frame % 2 ? 40 : 12, 0.04, &rng);
    std::vector<std::vector<Centroid>> centroids =
        testing::ProjectPoints(rig, points, 0.2, 0.1, &rng, nullptr);
    for (std::vector<Centroid>& camera : centroids)
      for (int g = 0; g < frame % 3; ++g)
        camera.push_back({Eigen::Vector2d(px(rng), py(rng)), 3.0});
    const FrameViews views = Undistort(rig, centroids);
    const std::vector<FramePoint> fresh = FindCorrespondences(rig, geometry, views);
    const std::vector<FramePoint> reused = matcher.Find(rig, geometry, views);
    ASSERT_EQ(reused.size(), fresh.size()) << "frame " << frame;
    EXPECT_GE(fresh.size(), points.size() - 2) << "frame " << frame;
    for (size_t i = 0; i < fresh.size(); ++i) {
      EXPECT_EQ(reused[i].views, fresh[i].views) << "frame " << frame;
      EXPECT_EQ(reused[i].position, fresh[i].position) << "frame " << frame;
      EXPECT_EQ(reused[i].rms_px, fresh[i].rms_px) << "frame " << frame;
    }
  }
}

// Reusing an evaluated gathering's verdict (the default) gives exactly the points of evaluating
// every seed's gathering (reuse_evaluations false, the matcher before), on random frames made to
// repeat gatherings: markers 15 mm apart, views pushed 1 to 3 px off (the evaluation drops them,
// so their pairs stay uncovered and seed the same gathering again), merged blobs, spurious blobs.
TEST(Correspondence, ReusedEvaluationsGiveTheSamePoints) {
  const Rig rig = testing::RingRig(8);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> unit(0.0, 1.0), px(0.0, 1279.0), py(0.0, 1023.0);
  CorrespondenceOptions every;
  every.reuse_evaluations = false;
  long points_found = 0;
  for (int frame = 0; frame < 40; ++frame) {
    const std::vector<Eigen::Vector3d> points = MarkerCloud(10 + frame % 4 * 10, 0.015, &rng);
    std::vector<std::vector<Centroid>> centroids =
        testing::ProjectPoints(rig, points, 0.2, 0.1, &rng, nullptr);
    for (std::vector<Centroid>& camera : centroids) {
      for (Centroid& centroid : camera)
        if (unit(rng) < 0.1)
          centroid.pixel.x() += (unit(rng) < 0.5 ? -1.0 : 1.0) * (1 + 2 * unit(rng));
      if (camera.size() > 3 && unit(rng) < 0.3) {  // two centroids merged into one blob
        camera[0].pixel = 0.5 * (camera[0].pixel + camera[1].pixel);
        camera.erase(camera.begin() + 1);
      }
      for (int g = 0; g < frame % 3; ++g)
        camera.push_back({Eigen::Vector2d(px(rng), py(rng)), 3.0});
    }
    const FrameViews views = Undistort(rig, centroids);
    const std::vector<FramePoint> reused = FindCorrespondences(rig, geometry, views);
    const std::vector<FramePoint> evaluated = FindCorrespondences(rig, geometry, views, every);
    ASSERT_EQ(reused.size(), evaluated.size()) << "frame " << frame;
    for (size_t i = 0; i < reused.size(); ++i) {
      EXPECT_EQ(reused[i].views, evaluated[i].views) << "frame " << frame;
      EXPECT_EQ(reused[i].position, evaluated[i].position) << "frame " << frame;
      EXPECT_EQ(reused[i].rms_px, evaluated[i].rms_px) << "frame " << frame;
    }
    points_found += static_cast<long>(reused.size());
  }
  EXPECT_GT(points_found, 40 * 20);  // the frames are matched, not empty
}

TEST(Correspondence, OptionsAreChecked) {
  CorrespondenceOptions options;
  EXPECT_EQ(options.Check(), "");
  options.min_views = 1;
  EXPECT_NE(options.Check(), "");
  options = {};
  options.pair_max_px = 0.0;
  EXPECT_NE(options.Check(), "");
}

}  // namespace
}  // namespace hamilton
