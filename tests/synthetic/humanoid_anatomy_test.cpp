// The synthetic humanoid is built to the anatomical rules of synthetic/humanoid_anatomy.h: checked
// here on the built skeleton (its joint centres against its markers), for the nominal body and for
// changed proportions.
#include "synthetic/humanoid_anatomy.h"

#include <gtest/gtest.h>

#include "synthetic/humanoid.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

struct RestPoints {
  NamedPoints joints, markers;
};

RestPoints Rest(const HumanoidOptions& options) {
  const Skeleton skeleton = MakeHumanoid(options).skeleton;
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  const std::vector<Rigid3d> frames = ForwardKinematics(skeleton, rest);
  const std::vector<Eigen::Vector3d> markers = MarkerPositions(skeleton, rest);
  RestPoints out;
  for (size_t s = 0; s < frames.size(); ++s)
    out.joints[skeleton.segments[s].name] = frames[s].translation;
  for (size_t m = 0; m < markers.size(); ++m) out.markers[skeleton.markers[m].name] = markers[m];
  return out;
}

void ExpectRules(const HumanoidOptions& options) {
  const RestPoints p = Rest(options);
  const NamedPoints& j = p.joints;
  const NamedPoints& m = p.markers;
  constexpr double kTol = 2e-6;  // offsets are rounded to the micrometre
  EXPECT_MATRIX_NEAR(j.at("shank_l"), 0.5 * (m.at("LKNE") + m.at("LKNM")), kTol);
  EXPECT_MATRIX_NEAR(j.at("foot_r"), 0.5 * (m.at("RANK") + m.at("RMED")), kTol);
  EXPECT_MATRIX_NEAR(j.at("hand_l"), 0.5 * (m.at("LWRA") + m.at("LWRB")), kTol);
  EXPECT_MATRIX_NEAR(j.at("pelvis"),
                     0.25 * (m.at("LASI") + m.at("RASI") + m.at("LPSI") + m.at("RPSI")), kTol);
  EXPECT_MATRIX_NEAR(j.at("neck"), 0.5 * (m.at("C7") + m.at("CLAV")), kTol);
  EXPECT_MATRIX_NEAR(j.at("upperarm_r"),
                     m.at("RSHO") - Eigen::Vector3d(0, 0, kShoulderDropM * options.scale), kTol);
  EXPECT_MATRIX_NEAR(j.at("toes_l"), m.at("LTOE") - Eigen::Vector3d(0, 0, kToeDepthM), kTol);
  // Harrington: the hips lie symmetric about the pelvis's mid-plane, below and behind the ASIS.
  EXPECT_NEAR(j.at("thigh_l").x(), -j.at("thigh_r").x(), kTol);
  EXPECT_LT(j.at("thigh_l").z(), m.at("LASI").z() - 0.05);
  EXPECT_LT(j.at("thigh_l").y(), m.at("LASI").y() - 0.03);
}

TEST(HumanoidAnatomy, TheNominalBodyFollowsTheRules) { ExpectRules(HumanoidOptions{}); }

TEST(HumanoidAnatomy, ChangedProportionsFollowTheRules) {
  HumanoidOptions options;
  options.scale = 0.92;
  options.arm_factor = 1.05;
  options.leg_factor = 0.96;
  ExpectRules(options);
  // Longer arms, shorter legs: the forearm along the arm (x in the T-pose) and the shank along the
  // leg (z) change length by those factors.
  const RestPoints nominal = Rest(HumanoidOptions{}), changed = Rest(options);
  auto along = [](const RestPoints& p, const char* a, const char* b, int axis) {
    return (p.joints.at(a) - p.joints.at(b))[axis];
  };
  EXPECT_NEAR(along(changed, "forearm_l", "hand_l", 0),
              0.92 * 1.05 * along(nominal, "forearm_l", "hand_l", 0), 2e-6);
  EXPECT_NEAR(along(changed, "shank_r", "foot_r", 2),
              0.92 * 0.96 * along(nominal, "shank_r", "foot_r", 2), 2e-6);
}

}  // namespace
}  // namespace hamilton
