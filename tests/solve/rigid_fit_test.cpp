#include "solve/rigid_fit.h"

#include <random>

#include <gtest/gtest.h>

#include "solve/initial_pose.h"
#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(FitRigid, RecoversARandomTransformExactly) {
  std::mt19937 rng(21);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3d b_from_a(testing::RandomRotation(rng, M_PI),
                           Eigen::Vector3d(normal(rng), normal(rng), normal(rng)));
    std::vector<Eigen::Vector3d> a, b;
    for (int i = 0; i < 3 + trial % 4; ++i) {
      a.push_back(0.2 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)));
      b.push_back(b_from_a * a.back());
    }
    const std::optional<Rigid3d> fit = FitRigid(a, b);
    ASSERT_TRUE(fit.has_value());
    EXPECT_LT(testing::AngleBetween(fit->rotation, b_from_a.rotation), 1e-9);
    EXPECT_MATRIX_NEAR(fit->translation, b_from_a.translation, 1e-9);
  }
}

TEST(FitRigid, WeightsSelectThePointsThatCount) {
  std::mt19937 rng(22);
  const Rigid3d b_from_a(testing::RandomRotation(rng, M_PI), Eigen::Vector3d(1, 2, 3));
  std::vector<Eigen::Vector3d> a = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  std::vector<Eigen::Vector3d> b;
  for (const auto& p : a) b.push_back(b_from_a * p);
  b[3] += Eigen::Vector3d(0.5, 0.5, 0.5);  // an outlier, weighted out
  const std::optional<Rigid3d> fit = FitRigid(a, b, {1.0, 1.0, 1.0, 0.0});
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(testing::AngleBetween(fit->rotation, b_from_a.rotation), 1e-9);
}

TEST(FitRigid, RefusesTooFewOrCollinearPoints) {
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(FitRigid(two, two).has_value());
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_FALSE(FitRigid(line, line).has_value());
}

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
