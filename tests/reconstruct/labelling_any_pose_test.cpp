#include "reconstruct/labelling_any_pose.h"

#include <gtest/gtest.h>

#include "tests/reconstruct/pose_scene_testing.h"

namespace hamilton {
namespace {

using testing::RandomPose;
using testing::Scene;

// Removes the points of `markers` (they are hidden in this frame).
void Hide(Scene* scene, const std::vector<int>& markers) {
  for (int m : markers) {
    const auto it = std::find(scene->truth.begin(), scene->truth.end(), m);
    if (it == scene->truth.end()) continue;
    scene->points.erase(scene->points.begin() + (it - scene->truth.begin()));
    scene->truth.erase(it);
  }
}

struct Score {
  int visible = 0, right = 0, wrong = 0;
};

Score Check(const Scene& scene, const AnyPoseFit& fit) {
  Score s;
  for (int m : scene.truth) s.visible += m >= 0;
  for (size_t m = 0; m < fit.point_of_marker.size(); ++m) {
    const int i = fit.point_of_marker[m];
    if (i < 0) continue;
    if (scene.truth[i] == static_cast<int>(m)) {
      ++s.right;
    } else {
      ++s.wrong;
      ADD_FAILURE() << scene.skeleton.markers[m].name << " took the point of "
                    << (scene.truth[i] < 0 ? "a ghost"
                                           : scene.skeleton.markers[scene.truth[i]].name);
    }
  }
  return s;
}

// Any pose, anywhere, any heading, with ghosts: no marker takes a wrong point and nearly all are
// found (the rest stay unlabelled).
TEST(LabellingAnyPose, RandomPosesWithGhosts) {
  Score total;
  for (uint32_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = RandomPose(seed, 6);
    const AnyPoseFit fit = FitAnyPose(scene.skeleton, scene.points);
    const Score s = Check(scene, fit);
    total.visible += s.visible;
    total.right += s.right;
    total.wrong += s.wrong;
    EXPECT_GE(fit.posed_segments, 9);  // of the 11 segments with three or more markers
  }
  EXPECT_EQ(total.wrong, 0);
  EXPECT_GE(total.right, 0.97 * total.visible) << total.right << " of " << total.visible;
}

// Hidden markers: those on posed segments are anchored where the segment puts them. A limb whose
// constellation lost a marker is not posed, and its chain beyond it (e.g. a forearm's upper arm
// and hand markers) may stay unlabelled in this frame; the labeller finds them in later frames.
TEST(LabellingAnyPose, HiddenMarkersAreAnchored) {
  Score total;
  for (uint32_t seed = 21; seed <= 30; ++seed) {
    SCOPED_TRACE(seed);
    Scene scene = RandomPose(seed, 3);
    const std::vector<int> hidden = {static_cast<int>(seed % 45), static_cast<int>(seed * 7 % 45)};
    Hide(&scene, hidden);
    const AnyPoseFit fit = FitAnyPose(scene.skeleton, scene.points);
    const Score s = Check(scene, fit);
    total.visible += s.visible;
    total.right += s.right;
    total.wrong += s.wrong;
    for (int m : hidden) {
      EXPECT_EQ(fit.point_of_marker[m], -1);
      const int segment = scene.skeleton.markers[m].segment;
      if (!fit.world_from_segment[segment]) continue;
      ASSERT_TRUE(fit.anchored[m]);
      const Eigen::Vector3d truth =
          scene.world_from_segment[segment] * scene.skeleton.markers[m].offset_in_segment;
      // The segment's Kabsch pose from 2-4 noisy markers, extrapolated up to ~0.3 m.
      EXPECT_LT((fit.anchor[m] - truth).norm(), 0.005);
    }
  }
  EXPECT_EQ(total.wrong, 0);
  EXPECT_GE(total.right, 0.95 * total.visible) << total.right << " of " << total.visible;
}

TEST(LabellingAnyPose, NoPointsNoLabels) {
  const Humanoid humanoid = MakeHumanoid();
  const AnyPoseFit fit = FitAnyPose(humanoid.skeleton, {});
  EXPECT_EQ(fit.matched, 0);
  EXPECT_EQ(fit.posed_segments, 0);
  EXPECT_EQ(fit.point_of_marker, std::vector<int>(humanoid.skeleton.markers.size(), -1));
}

TEST(LabellingAnyPose, OptionsAreChecked) {
  EXPECT_TRUE(AnyPoseOptions{}.Check().empty());
  AnyPoseOptions options;
  options.joint_gate_m = -1.0;
  EXPECT_FALSE(options.Check().empty());
  EXPECT_THROW(FitAnyPose(MakeHumanoid().skeleton, {}, options), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
