#include "reconstruct/predicted_matching.h"

#include <algorithm>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "reconstruct/reconstruct_session.h"
#include "synthetic/synthetic_session.h"
#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

using Views = std::vector<std::pair<int, int>>;

// 0.5 s of `small` (120 frames at 240 Hz: the T-pose, then walking), its true rig.
const SyntheticSession& ShortSmall() {
  static const SyntheticSession session = [] {
    SyntheticSessionOptions options = SyntheticPreset("small");
    options.seed = 5;
    options.duration_s = 0.5;
    return GenerateSyntheticSession(options);
  }();
  return session;
}

FrameViews Undistorted(const Rig& rig, const std::vector<std::vector<Centroid>>& centroids) {
  std::vector<const std::vector<Centroid>*> lists;
  for (const std::vector<Centroid>& c : centroids) lists.push_back(&c);
  return UndistortFrame(rig, lists);
}

// The full matcher's points of one frame, ghosts dropped: the reference.
std::vector<FramePoint> FullPoints(const Rig& rig, const FrameViews& frame) {
  std::vector<FramePoint> points = FindCorrespondences(rig, ComputeRigGeometry(rig), frame);
  DropGhostPoints(rig, {}, &points);
  return points;
}

std::map<Views, Eigen::Vector3d> ByViews(const std::vector<FramePoint>& points) {
  std::map<Views, Eigen::Vector3d> out;
  for (const FramePoint& p : points) out[p.views] = p.position;
  return out;
}

// The same points (views) at the same positions to the refinement's tolerance: a predicted point's
// refinement starts from its prediction, the full matcher's from the linear estimate, and each
// stops within the step tolerance of the same minimum.
void ExpectSamePoints(const std::vector<FramePoint>& a, const std::vector<FramePoint>& b) {
  const double tolerance = 2.0 * TriangulationOptions().step_tolerance_m;
  const std::map<Views, Eigen::Vector3d> by_a = ByViews(a), by_b = ByViews(b);
  ASSERT_EQ(by_a.size(), by_b.size());
  for (auto x = by_a.begin(), y = by_b.begin(); x != by_a.end(); ++x, ++y) {
    ASSERT_EQ(x->first, y->first);
    EXPECT_LT((x->second - y->second).norm(), tolerance);
  }
}

// On a walking take the predicted points are the full matcher's: the same views (a handful of
// frames may differ where the greedy order of the full matcher and the prediction part ways),
// the same positions to the refinement's tolerance (each refinement stops within the step
// tolerance of the same minimum, from the prediction or from the linear estimate: twice the
// tolerance apart at most, as ExpectSamePoints says), and every predicted point seen by three
// cameras or more that the full matcher does not make is one true marker's centroids.
TEST(PredictedMatching, SamePointsAsTheFullMatcher) {
  const SyntheticSession& session = ShortSmall();
  const Rig& rig = session.rig;
  const RigGeometry geometry = ComputeRigGeometry(rig);
  PredictedMatcher matcher({}, {}, {});
  int same_frames = 0;
  const int frames = session.capture.num_frames;
  for (int f = 0; f < frames; ++f) {
    std::vector<std::vector<Centroid>> centroids;
    for (const CameraCentroids& camera : session.capture.centroids)
      centroids.push_back(camera.frames[f]);
    const FrameViews views = Undistorted(rig, centroids);
    int ghosts = 0;
    const std::vector<FramePoint> predicted = matcher.Next(rig, geometry, views, &ghosts);
    const std::map<Views, Eigen::Vector3d> full = ByViews(FullPoints(rig, views));
    int shared = 0;
    for (const FramePoint& p : predicted) {
      const auto it = full.find(p.views);
      if (it != full.end()) {
        ++shared;
        EXPECT_LT((it->second - p.position).norm(), 2.0 * TriangulationOptions().step_tolerance_m)
            << "frame " << f;
      }
      if (p.num_views() < 3 || it != full.end()) continue;
      // A point the full matcher does not make: one true marker's centroids (a blob merged with a
      // neighbour's may be among them, as the full matcher takes it too: it lies within a pixel of
      // both).
      int marker = kMergedCentroid;
      for (const auto& [c, k] : p.views)
        if (session.capture.source[c][f][k] != kMergedCentroid)
          marker = session.capture.source[c][f][k];
      EXPECT_GE(marker, 0) << "frame " << f;
      for (const auto& [c, k] : p.views) {
        const int source = session.capture.source[c][f][k];
        EXPECT_TRUE(source == marker || source == kMergedCentroid)
            << "frame " << f << " camera " << c << " source " << source << " marker " << marker;
      }
    }
    same_frames +=
        shared == static_cast<int>(full.size()) && shared == static_cast<int>(predicted.size());
  }
  EXPECT_GE(same_frames, frames * 97 / 100);
  const PredictedMatchingSummary& s = matcher.summary();
  // After the first two frames (no velocity yet) nearly every marker comes from its prediction.
  EXPECT_GT(s.predicted_points, 0.85 * (s.predicted_points + s.full_points));
}

// Three frames of 40 markers moving at 1 m/s in the ring rig: frames 0 and 1 give the markers a
// velocity, frame 2 is matched from the predictions, unless something makes one ambiguous.
struct MovingScene {
  Rig rig = testing::RingRig(8);
  std::vector<std::vector<Eigen::Vector3d>> frames;  // true points per frame
  MovingScene() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-0.5, 0.5), z(0.2, 1.8);
    std::vector<Eigen::Vector3d> start;
    while (start.size() < 40) {
      const Eigen::Vector3d p(u(rng), 0.6 * u(rng), z(rng));
      bool apart = true;
      for (const Eigen::Vector3d& q : start) apart &= (p - q).norm() > 0.05;
      if (apart) start.push_back(p);
    }
    for (int f = 0; f < 3; ++f) {
      frames.emplace_back();
      for (const Eigen::Vector3d& p : start)
        frames.back().push_back(p + f * Eigen::Vector3d(1.0 / 240.0, 0.0, 0.0));
    }
  }
  // A marker more, 0.1 m behind marker m on camera c's ray through it: the two overlap in that
  // camera only.
  void AddBehind(int m, int c) {
    const Eigen::Vector3d center = rig.cameras[c].CenterInWorld();
    const Eigen::Vector3d ray = (frames[0][m] - center).normalized();
    for (std::vector<Eigen::Vector3d>& points : frames) points.push_back(points[m] + 0.1 * ray);
  }
  std::vector<std::vector<Centroid>> Centroids(
      int f, std::mt19937* rng, std::vector<std::vector<int>>* truth = nullptr) const {
    return testing::ProjectPoints(rig, frames[f], 0.2, 0.0, rng, truth);
  }
};

// Matches frames 0 and 1 of the scene, then frame 2 as given.
std::vector<FramePoint> MatchThird(const MovingScene& scene,
                                   const std::vector<std::vector<Centroid>>& third,
                                   PredictedMatchingSummary* summary) {
  std::mt19937 rng(4);
  const RigGeometry geometry = ComputeRigGeometry(scene.rig);
  PredictedMatcher matcher({}, {}, {});
  int ghosts = 0;
  for (int f = 0; f < 2; ++f)
    matcher.Next(scene.rig, geometry, Undistorted(scene.rig, scene.Centroids(f, &rng)), &ghosts);
  const PredictedMatchingSummary before = matcher.summary();
  std::vector<FramePoint> points =
      matcher.Next(scene.rig, geometry, Undistorted(scene.rig, third), &ghosts);
  *summary = matcher.summary();
  summary->predicted_points -= before.predicted_points;
  summary->full_points -= before.full_points;
  summary->ambiguous -= before.ambiguous;
  summary->unverified -= before.unverified;
  return points;
}

TEST(PredictedMatching, PredictsEveryMarkerOfAPlainFrame) {
  const MovingScene scene;
  std::mt19937 rng(5);
  PredictedMatchingSummary summary;
  const std::vector<FramePoint> points = MatchThird(scene, scene.Centroids(2, &rng), &summary);
  EXPECT_EQ(points.size(), 40u);
  EXPECT_EQ(summary.predicted_points, 40);
  EXPECT_EQ(summary.full_points, 0);
}

// A spurious blob 1 px from a marker's centroid in one camera: that prediction is ambiguous and
// the full matcher decides it; the frame's points are the full matcher's.
TEST(PredictedMatching, GhostNextToAPredictionFallsBack) {
  const MovingScene scene;
  std::mt19937 rng(5);
  std::vector<std::vector<Centroid>> third = scene.Centroids(2, &rng);
  third[0].push_back({third[0][7].pixel + Eigen::Vector2d(1.0, 0.0), 3.0});
  PredictedMatchingSummary summary;
  const std::vector<FramePoint> points = MatchThird(scene, third, &summary);
  EXPECT_GE(summary.ambiguous, 1);
  EXPECT_GE(summary.full_points, 1);
  EXPECT_EQ(summary.predicted_points + summary.ambiguous, 40);
  ExpectSamePoints(points, FullPoints(scene.rig, Undistorted(scene.rig, third)));
}

// Two markers merged into one blob in one camera: both predictions claim it, both fall back.
TEST(PredictedMatching, MergedBlobFallsBack) {
  MovingScene scene;
  scene.AddBehind(7, 3);
  std::mt19937 rng(5);
  std::vector<std::vector<int>> truth;
  std::vector<std::vector<Centroid>> third = scene.Centroids(2, &rng, &truth);
  // Camera 3 reports the two overlapping blobs as one, at their mean.
  std::vector<Centroid>& camera = third[3];
  const int a = static_cast<int>(std::find(truth[3].begin(), truth[3].end(), 7) - truth[3].begin());
  const int b =
      static_cast<int>(std::find(truth[3].begin(), truth[3].end(), 40) - truth[3].begin());
  ASSERT_LT(std::max(a, b), static_cast<int>(camera.size()));
  ASSERT_LT((camera[a].pixel - camera[b].pixel).norm(), 2.0);
  camera[a].pixel = 0.5 * (camera[a].pixel + camera[b].pixel);
  camera.erase(camera.begin() + b);
  PredictedMatchingSummary summary;
  const std::vector<FramePoint> points = MatchThird(scene, third, &summary);
  EXPECT_GE(summary.ambiguous, 2);
  EXPECT_EQ(summary.predicted_points + summary.ambiguous, 41);
  ExpectSamePoints(points, FullPoints(scene.rig, Undistorted(scene.rig, third)));
}

// Two samples agree: both missing (NaN), or within `tolerance` metres.
bool Agree(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance) {
  if (!a.allFinite() || !b.allFinite()) return a.allFinite() == b.allFinite();
  return (a - b).norm() <= tolerance;
}

// Reconstruct gives the same take with the predicted matcher on one thread or two (stretches,
// not threads, decide), and the same markers as with the full matcher on every frame.
TEST(PredictedMatching, ReconstructIndependentOfThreadsAndAsTheFullMatcher) {
  const SyntheticSession& session = ShortSmall();
  const Skeleton skeleton = session.humanoid.skeleton;
  ReconstructOptions options;
  options.predicted_matching.stretch_frames = 50;
  options.num_threads = 1;
  const MarkerTrajectories one =
      Reconstruct(session.rig, session.capture.centroids, 240.0, &skeleton, options);
  options.num_threads = 2;
  const MarkerTrajectories two =
      Reconstruct(session.rig, session.capture.centroids, 240.0, &skeleton, options);
  ASSERT_EQ(one.positions.size(), two.positions.size());
  for (size_t i = 0; i < one.positions.size(); ++i)
    ASSERT_TRUE(Agree(one.positions[i], two.positions[i], 0.0)) << "sample " << i;
  options.predicted_matching.enabled = false;
  const MarkerTrajectories full =
      Reconstruct(session.rig, session.capture.centroids, 240.0, &skeleton, options);
  ASSERT_EQ(full.labels, one.labels);
  ASSERT_EQ(full.positions.size(), one.positions.size());
  int differ = 0;
  for (size_t i = 0; i < full.positions.size(); ++i)
    differ += !Agree(full.positions[i], one.positions[i], 1e-6);
  EXPECT_LE(differ, static_cast<int>(full.positions.size() / 200));
}

TEST(PredictedMatching, OptionsAreChecked) {
  PredictedMatchingOptions options;
  EXPECT_EQ(options.Check(), "");
  options.min_views = 2;
  EXPECT_NE(options.Check(), "");
  options = {};
  options.gate_px = 0.0;
  EXPECT_NE(options.Check(), "");
  options = {};
  options.stretch_frames = 0;
  EXPECT_NE(options.Check(), "");
  ReconstructOptions reconstruct;
  reconstruct.predicted_matching.max_step_m = -1.0;
  EXPECT_NE(reconstruct.Check(), "");
}

}  // namespace
}  // namespace hamilton
