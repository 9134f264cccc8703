#include "synthetic/humanoid.h"

#include <map>
#include <set>

#include <gtest/gtest.h>

#include "tests/testing.h"

namespace hamilton {
namespace {

const char* const kPlugInGait[] = {"LFHD", "RFHD", "LBHD", "RBHD", "C7",   "T10",  "CLAV", "STRN",
                                   "RBAK", "LSHO", "LUPA", "LELB", "LFRM", "LWRA", "LWRB", "LFIN",
                                   "RSHO", "RUPA", "RELB", "RFRM", "RWRA", "RWRB", "RFIN", "LASI",
                                   "RASI", "LPSI", "RPSI", "LTHI", "LKNE", "LTIB", "LANK", "LHEE",
                                   "LTOE", "RTHI", "RKNE", "RTIB", "RANK", "RHEE", "RTOE"};

TEST(SyntheticHumanoid, SkeletonIsWellFormed) {
  const Humanoid humanoid = MakeHumanoid();
  const Skeleton& skeleton = humanoid.skeleton;
  EXPECT_EQ(skeleton.Check(), "");
  EXPECT_EQ(skeleton.segments.size(), 22u);
  EXPECT_EQ(skeleton.markers.size(), 45u);
  EXPECT_EQ(skeleton.segments[0].name, "pelvis");
  for (const char* name : kPlugInGait) EXPECT_TRUE(skeleton.FindMarker(name).has_value()) << name;
  for (const char* name :
       {"pelvis", "spine_lower", "spine_upper", "thorax", "neck", "head", "clavicle_l",
        "upperarm_r", "forearm_l", "hand_r", "thigh_l", "shank_r", "foot_l", "toes_r"})
    EXPECT_TRUE(skeleton.FindSegment(name).has_value()) << name;
  HumanoidOptions options;
  options.medial_markers = false;
  EXPECT_EQ(MakeHumanoid(options).skeleton.markers.size(), 39u);
}

TEST(SyntheticHumanoid, RestPoseIsAnUprightTPoseFacingPlusY) {
  const Humanoid humanoid = MakeHumanoid();
  const Skeleton& skeleton = humanoid.skeleton;
  const std::vector<Eigen::Vector3d> markers =
      MarkerPositions(skeleton, SkeletonPose::Rest(skeleton));
  auto at = [&](const char* name) { return markers[*skeleton.FindMarker(name)]; };
  EXPECT_GT(at("LFHD").z(), 1.65);
  EXPECT_LT(at("LHEE").z(), 0.06);
  EXPECT_LT(at("LFIN").x(), -0.7);  // left arm out along -X
  EXPECT_GT(at("RFIN").x(), 0.7);
  EXPECT_GT(at("STRN").y(), at("T10").y());  // chest in front
  EXPECT_GT(at("LTOE").y(), at("LHEE").y());
  EXPECT_NEAR(at("LASI").z(), at("RASI").z(), 1e-12);
  EXPECT_NEAR(at("LASI").x(), -at("RASI").x(), 1e-12);
}

TEST(SyntheticHumanoid, MarkersAreApartAndOutsideTheBody) {
  const Humanoid humanoid = MakeHumanoid();
  const Skeleton& skeleton = humanoid.skeleton;
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  const std::vector<Eigen::Vector3d> markers = MarkerPositions(skeleton, rest);
  const std::vector<Rigid3d> frames = ForwardKinematics(skeleton, rest);
  for (size_t i = 0; i < markers.size(); ++i) {
    for (size_t j = i + 1; j < markers.size(); ++j) {
      const double d = (markers[i] - markers[j]).norm();
      EXPECT_GT(d, skeleton.markers[i].segment == skeleton.markers[j].segment ? 0.03 : 0.04)
          << skeleton.markers[i].name << " " << skeleton.markers[j].name;
    }
    for (const BodyCapsule& c : humanoid.capsules) {
      const double d = PointSegmentDistance(markers[i], frames[c.segment] * c.a_in_segment,
                                            frames[c.segment] * c.b_in_segment);
      EXPECT_GT(d, c.radius_m + 0.004) << skeleton.markers[i].name << " inside the capsule of "
                                       << skeleton.segments[c.segment].name;
    }
  }
}

TEST(SyntheticHumanoid, MarkedSegmentsCarryEnoughMarkers) {
  const Skeleton skeleton = MakeHumanoid().skeleton;
  std::map<std::string, std::vector<Eigen::Vector3d>> by_segment;
  for (const MarkerAttachment& m : skeleton.markers)
    by_segment[skeleton.segments[m.segment].name].push_back(m.offset_in_segment);
  auto non_collinear = [](const std::vector<Eigen::Vector3d>& p) {
    for (size_t k = 2; k < p.size(); ++k)
      if ((p[1] - p[0]).cross(p[k] - p[0]).norm() > 1e-4) return true;
    return false;
  };
  for (const char* name : {"pelvis", "thorax", "head", "forearm_l", "forearm_r", "thigh_l",
                           "thigh_r", "shank_l", "shank_r", "foot_l", "foot_r"}) {
    ASSERT_GE(by_segment[name].size(), 3u) << name;
    EXPECT_TRUE(non_collinear(by_segment[name])) << name;
  }
  EXPECT_EQ(by_segment["pelvis"].size(), 4u);
  EXPECT_EQ(by_segment["head"].size(), 4u);
  EXPECT_EQ(by_segment["thorax"].size(), 5u);
}

TEST(SyntheticHumanoid, ScaleAndPlacement) {
  // The root (the mean of the pelvis markers, synthetic/humanoid_anatomy.h) scales about the floor
  // point below the body's centre line, which root_xy places.
  const Eigen::Vector3d nominal = MakeHumanoid().skeleton.segments[0].offset_in_parent;
  EXPECT_NEAR(nominal.x(), 0.0, 1e-9);
  EXPECT_NEAR(nominal.z(), 1.015, 1e-9);
  HumanoidOptions options;
  options.scale = 1.1;
  options.root_xy = Eigen::Vector2d(0.5, -0.25);
  const Skeleton skeleton = MakeHumanoid(options).skeleton;
  EXPECT_MATRIX_NEAR(skeleton.segments[0].offset_in_parent,
                     Eigen::Vector3d(0.5, -0.25 + 1.1 * nominal.y(), 1.1 * nominal.z()), 1e-6);
  options.scale = 10.0;
  EXPECT_THROW(MakeHumanoid(options), std::invalid_argument);
}

TEST(SyntheticHumanoid, SegmentDistances) {
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0);
  EXPECT_NEAR(PointSegmentDistance(Eigen::Vector3d(0.5, 1, 0), a, b), 1.0, 1e-12);
  EXPECT_NEAR(PointSegmentDistance(Eigen::Vector3d(2, 0, 0), a, b), 1.0, 1e-12);
  EXPECT_NEAR(SegmentSegmentDistance(a, b, Eigen::Vector3d(0.5, -1, 2), Eigen::Vector3d(0.5, 1, 2)),
              2.0, 1e-12);
  EXPECT_NEAR(SegmentSegmentDistance(a, b, Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(4, 0, 0)), 2.0,
              1e-12);
  EXPECT_NEAR(SegmentSegmentDistance(a, a, b, b), 1.0, 1e-12);
}

}  // namespace
}  // namespace hamilton
