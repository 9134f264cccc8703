// The synthetic functional take (synthetic/functional_take.h): its length, the protocol's
// amplitudes at the hips and knees, one leg at a time, and the options' checks.
#include "synthetic/functional_take.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "synthetic/humanoid.h"

namespace hamilton {
namespace {

constexpr double kRad = M_PI / 180.0;

double AngleDeg(const Eigen::Quaterniond& q) {
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())) / kRad;
}

TEST(FunctionalTake, EachLegInTurnThroughItsArcsAndKneeFlexion) {
  const Skeleton skeleton = MakeHumanoid().skeleton;
  FunctionalTakeOptions options;
  options.knee_rotation_deg = 0.0;  // the knee's angle is then its flexion alone
  const double rate = 100.0;
  const std::vector<SkeletonPose> poses = FunctionalPoses(skeleton, options, rate);
  ASSERT_EQ(static_cast<int>(poses.size()), std::lround(options.DurationS() * rate));
  const int thigh_l = *skeleton.FindSegment("thigh_l"), thigh_r = *skeleton.FindSegment("thigh_r");
  const int shank_l = *skeleton.FindSegment("shank_l"), shank_r = *skeleton.FindSegment("shank_r");
  double hip_max[2] = {0, 0}, knee_max[2] = {0, 0};
  int left_end = -1, right_start = -1;
  for (size_t f = 0; f < poses.size(); ++f) {
    const double hl = AngleDeg(poses[f].rotations[thigh_l]),
                 hr = AngleDeg(poses[f].rotations[thigh_r]);
    const double kl = AngleDeg(poses[f].rotations[shank_l]),
                 kr = AngleDeg(poses[f].rotations[shank_r]);
    // One leg at a time: while one moves the other stands at rest.
    EXPECT_TRUE(hl + kl < 1e-9 || hr + kr < 1e-9) << "frame " << f;
    if (hl + kl > 1e-9) left_end = static_cast<int>(f);
    if (right_start < 0 && hr + kr > 1e-9) right_start = static_cast<int>(f);
    hip_max[0] = std::max(hip_max[0], hl);
    hip_max[1] = std::max(hip_max[1], hr);
    knee_max[0] = std::max(knee_max[0], kl);
    knee_max[1] = std::max(knee_max[1], kr);
  }
  EXPECT_LT(left_end, right_start);  // the left leg first
  EXPECT_GT(right_start - left_end, options.still_s * rate - 2);
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(hip_max[side], std::max(options.hip_arc_deg, options.circumduction_deg), 0.5);
    EXPECT_NEAR(knee_max[side], options.knee_flexion_deg, 0.5);
  }
  // It starts and ends standing (the sway only).
  for (int k : {0, static_cast<int>(poses.size()) - 1})
    for (int s : {thigh_l, thigh_r, shank_l, shank_r})
      EXPECT_LT(AngleDeg(poses[k].rotations[s]), 1e-9);
  // Knee flexion moves the foot backwards (-y: the humanoid faces +y), not through the floor.
  const Eigen::Vector3d down = Eigen::Vector3d(0, 0, -1);
  for (const SkeletonPose& pose : poses) {
    const Eigen::Vector3d shank = pose.rotations[shank_l] * down;
    EXPECT_LE(shank.y(), 1e-12);
  }
}

TEST(FunctionalTake, LeftAbductionGoesLeftRightAbductionGoesRight) {
  const Skeleton skeleton = MakeHumanoid().skeleton;
  FunctionalTakeOptions options;
  const double rate = 100.0;
  const std::vector<SkeletonPose> poses = FunctionalPoses(skeleton, options, rate);
  const int thigh_l = *skeleton.FindSegment("thigh_l"), thigh_r = *skeleton.FindSegment("thigh_r");
  double left_min_x = 0, right_max_x = 0;  // the thighs' lowest direction, world x (left is -x)
  for (const SkeletonPose& pose : poses) {
    left_min_x = std::min(left_min_x, (pose.rotations[thigh_l] * Eigen::Vector3d(0, 0, -1)).x());
    right_max_x = std::max(right_max_x, (pose.rotations[thigh_r] * Eigen::Vector3d(0, 0, -1)).x());
  }
  EXPECT_NEAR(left_min_x, -std::sin(options.hip_arc_deg * kRad), 0.01);
  EXPECT_NEAR(right_max_x, std::sin(options.hip_arc_deg * kRad), 0.01);
}

TEST(FunctionalTakeOptions, CheckNamesTheBadField) {
  FunctionalTakeOptions o;
  EXPECT_EQ(o.Check(), "");
  o.hip_arc_deg = 90.0;
  EXPECT_NE(o.Check().find("hip_arc_deg"), std::string::npos);
  o = FunctionalTakeOptions{};
  o.take = "a/b";
  EXPECT_NE(o.Check().find("take"), std::string::npos);
  o = FunctionalTakeOptions{};
  o.knee_repeats = -1;
  EXPECT_NE(o.Check().find("knee_repeats"), std::string::npos);
  EXPECT_THROW(FunctionalPoses(MakeHumanoid().skeleton, o, 100.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
