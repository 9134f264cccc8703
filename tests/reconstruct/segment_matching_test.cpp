#include "reconstruct/segment_matching.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/reconstruct/pose_scene_testing.h"

namespace hamilton {
namespace {

using testing::kNoiseM;
using testing::RandomPose;
using testing::Scene;

std::vector<int> MarkersOf(const Skeleton& skeleton, int segment) {
  std::vector<int> out;
  for (size_t m = 0; m < skeleton.markers.size(); ++m)
    if (skeleton.markers[m].segment == segment) out.push_back(static_cast<int>(m));
  return out;
}

// The rank of the true hypothesis among `hypotheses` (-1 when absent), checking its pose.
int TrueRank(const Scene& scene, int segment, const std::vector<SegmentHypothesis>& hypotheses) {
  const std::vector<int> markers = MarkersOf(scene.skeleton, segment);
  for (size_t r = 0; r < hypotheses.size(); ++r) {
    const SegmentHypothesis& h = hypotheses[r];
    bool right = true;
    for (size_t k = 0; k < markers.size(); ++k)
      right = right && h.point_of_marker[k] >= 0 && scene.truth[h.point_of_marker[k]] == markers[k];
    if (!right) continue;
    // Kabsch over 3-5 markers: the pose is good to a few noise sigmas over their spread.
    double spread = 1.0;
    for (int a : markers)
      for (int b : markers)
        if (a != b)
          spread = std::min(spread, (scene.skeleton.markers[a].offset_in_segment -
                                     scene.skeleton.markers[b].offset_in_segment)
                                        .norm());
    const Rigid3d& truth = scene.world_from_segment[segment];
    EXPECT_LT((h.world_from_segment.translation - truth.translation).norm(), 10.0 * kNoiseM);
    EXPECT_LT(h.world_from_segment.rotation.angularDistance(truth.rotation),
              5.0 * kNoiseM / spread);
    EXPECT_LT(h.rms_m, 4.0 * kNoiseM);
    return static_cast<int>(r);
  }
  return -1;
}

std::vector<Eigen::Vector3d> Offsets(const Skeleton& skeleton, int segment) {
  std::vector<Eigen::Vector3d> out;
  for (int m : MarkersOf(skeleton, segment)) out.push_back(skeleton.markers[m].offset_in_segment);
  return out;
}

// The thorax's five markers have no mirror twin: its true pose comes first, with every marker.
TEST(SegmentMatching, AsymmetricSegmentComesFirst) {
  for (uint32_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = RandomPose(seed, 8);
    const int thorax = *scene.skeleton.FindSegment("thorax");
    const std::vector<SegmentHypothesis> h =
        MatchSegment(Offsets(scene.skeleton, thorax), scene.points);
    ASSERT_FALSE(h.empty());
    EXPECT_EQ(h.front().matched, 5);
    EXPECT_EQ(TrueRank(scene, thorax, h), 0);
  }
}

// A limb's triangle matches its own markers and the mirror image on the other side (the same
// distances), the pelvis's trapezoid itself flipped, the head's near-rectangle in four ways: the
// true pose is among those, with every marker.
TEST(SegmentMatching, SymmetricSegmentsAreFoundWithTheirTwins) {
  for (uint32_t seed = 11; seed <= 20; ++seed) {
    SCOPED_TRACE(seed);
    const Scene scene = RandomPose(seed, 8);
    for (const auto& [name, twins] : std::vector<std::pair<const char*, int>>{{"thigh_l", 2},
                                                                              {"shank_r", 2},
                                                                              {"foot_l", 2},
                                                                              {"forearm_r", 2},
                                                                              {"pelvis", 2},
                                                                              {"head", 4}}) {
      SCOPED_TRACE(name);
      const int segment = *scene.skeleton.FindSegment(name);
      const std::vector<SegmentHypothesis> h =
          MatchSegment(Offsets(scene.skeleton, segment), scene.points);
      const int rank = TrueRank(scene, segment, h);
      EXPECT_GE(rank, 0);
      EXPECT_LT(rank, twins);
    }
  }
}

// With one of the thorax's markers gone, any three of the rest still find it.
TEST(SegmentMatching, HiddenMarkerLeavesTheRest) {
  Scene scene = RandomPose(21, 5);
  const int thorax = *scene.skeleton.FindSegment("thorax");
  const int hidden = MarkersOf(scene.skeleton, thorax)[2];
  const auto it = std::find(scene.truth.begin(), scene.truth.end(), hidden);
  scene.points.erase(scene.points.begin() + (it - scene.truth.begin()));
  scene.truth.erase(it);
  const std::vector<SegmentHypothesis> h =
      MatchSegment(Offsets(scene.skeleton, thorax), scene.points);
  ASSERT_FALSE(h.empty());
  EXPECT_EQ(h.front().matched, 4);
  EXPECT_EQ(h.front().point_of_marker[2], -1);
  for (int k : {0, 1, 3, 4})
    EXPECT_EQ(scene.truth[h.front().point_of_marker[k]], MarkersOf(scene.skeleton, thorax)[k]);
}

TEST(SegmentMatching, RejectsTooFewMarkersAndBadOptions) {
  EXPECT_THROW(MatchSegment({Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()}, {}),
               std::invalid_argument);
  SegmentMatchOptions options;
  options.gate_m = 0.0;
  EXPECT_FALSE(options.Check().empty());
  EXPECT_TRUE(SegmentMatchOptions{}.Check().empty());
}

}  // namespace
}  // namespace hamilton
