#include "solve/initial_pose.h"

#include <random>

#include <gtest/gtest.h>

#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(InitialPose, RigidFitsGiveTheTruePoseWhenEverySegmentHasThreeMarkers) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(23);
  const SkeletonPose truth = testing::RandomPose(skeleton, rng);
  const SkeletonPose pose = InitialPose(skeleton, testing::Observe(skeleton, truth, rng));
  EXPECT_MATRIX_NEAR(pose.root_translation, truth.root_translation, 1e-9);
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    const std::string& name = skeleton.segments[s].name;
    if (name == "head" || name == "head_top" || name == "hand_r_fingers") {
      continue;  // no markers of their own
    }
    EXPECT_LT(testing::AngleBetween(pose.rotations[s], truth.rotations[s]), 1e-8) << name;
  }
}

TEST(InitialPose, FallsBackToAWholeBodyFitWithoutRootMarkers) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(24);
  SkeletonPose truth = SkeletonPose::Rest(skeleton);
  truth.rotations[0] = testing::RandomRotation(rng, M_PI);
  truth.root_translation = Eigen::Vector3d(0.3, -1.0, 1.1);
  std::vector<Eigen::Vector3d> observed = testing::Observe(skeleton, truth, rng);
  for (size_t m = 0; m < skeleton.markers.size(); ++m)
    if (skeleton.markers[m].segment == 0) observed[m].setConstant(NAN);
  const SkeletonPose pose = InitialPose(skeleton, observed);
  EXPECT_LT(testing::AngleBetween(pose.rotations[0], truth.rotations[0]), 1e-8);
  EXPECT_MATRIX_NEAR(pose.root_translation, truth.root_translation, 1e-8);
}

}  // namespace
}  // namespace hamilton
