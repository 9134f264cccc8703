#include "synthetic/static_take.h"

#include <gtest/gtest.h>

#include "synthetic/humanoid.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(StaticTake, SwaysAboutTheRestPoseWithZeroMean) {
  const Skeleton skeleton = MakeHumanoid().skeleton;
  StaticTakeOptions options;
  const std::vector<SkeletonPose> poses = StaticPoses(skeleton, options, 120.0);
  ASSERT_EQ(poses.size(), 120u);
  const SkeletonPose rest = SkeletonPose::Rest(skeleton);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double max_shift = 0.0, max_turn = 0.0;
  for (const SkeletonPose& p : poses) {
    mean += p.root_translation / poses.size();
    max_shift = std::max(max_shift, (p.root_translation - rest.root_translation).norm());
    max_turn = std::max(max_turn, p.rotations[0].angularDistance(Eigen::Quaterniond::Identity()));
    for (size_t s = 1; s < p.rotations.size(); ++s)
      EXPECT_LT(p.rotations[s].angularDistance(Eigen::Quaterniond::Identity()), 1e-15);
  }
  EXPECT_MATRIX_NEAR(mean, rest.root_translation, 1e-12);
  EXPECT_GT(max_shift, 0.5 * options.sway_m);
  EXPECT_LE(max_shift, std::sqrt(2.0) * options.sway_m + 1e-12);
  EXPECT_NEAR(max_turn, options.sway_deg * M_PI / 180.0, 1e-3 * M_PI / 180.0);
}

TEST(StaticTake, OptionsAreChecked) {
  StaticTakeOptions options;
  EXPECT_EQ(options.Check(), "");
  options.take = "a/b";
  EXPECT_NE(options.Check(), "");
  options = StaticTakeOptions{};
  options.sway_deg = 10.0;
  EXPECT_THROW(StaticPoses(MakeHumanoid().skeleton, options, 120.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
