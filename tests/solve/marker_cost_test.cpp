#include "solve/marker_cost.h"

#include <algorithm>
#include <random>
#include <string>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// Parameter blocks of one marker's cost, from a pose.
struct Blocks {
  std::vector<std::vector<double>> storage;
  std::vector<double*> pointers;
};

Blocks MakeBlocks(const Skeleton& skeleton, const SkeletonPose& pose, int marker) {
  Blocks b;
  b.storage.push_back(
      {pose.root_translation.x(), pose.root_translation.y(), pose.root_translation.z()});
  for (const int s : SegmentChain(skeleton, skeleton.markers[marker].segment)) {
    const Eigen::Quaterniond q = pose.rotations[s];
    b.storage.push_back({q.x(), q.y(), q.z(), q.w()});
  }
  for (auto& block : b.storage) b.pointers.push_back(block.data());
  return b;
}

TEST(SegmentChain, RunsFromTheRootToTheSegment) {
  const Skeleton skeleton = testing::TestSkeleton();
  const int hand = *skeleton.FindSegment("hand_l");
  const std::vector<int> chain = SegmentChain(skeleton, hand);
  ASSERT_EQ(chain.size(), 6u);  // pelvis spine chest upperarm forearm hand
  EXPECT_EQ(chain.front(), 0);
  EXPECT_EQ(chain.back(), hand);
  for (size_t i = 1; i < chain.size(); ++i)
    EXPECT_EQ(skeleton.segments[chain[i]].parent, chain[i - 1]);
}

TEST(MarkerCost, ResidualIsWeightedForwardKinematicsMinusObservation) {
  Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(11);
  const SkeletonPose pose = testing::RandomPose(skeleton, rng);
  for (size_t m = 0; m < skeleton.markers.size(); ++m) skeleton.markers[m].weight = 0.5 + 0.1 * m;
  const std::vector<Eigen::Vector3d> fk = MarkerPositions(skeleton, pose);
  const Eigen::Vector3d observed(0.1, -0.2, 0.9);
  for (size_t m = 0; m < skeleton.markers.size(); ++m) {
    const auto cost = MakeMarkerCost(skeleton, static_cast<int>(m), observed.data());
    Blocks blocks = MakeBlocks(skeleton, pose, static_cast<int>(m));
    ASSERT_EQ(cost->parameter_block_sizes().size(), blocks.pointers.size());
    Eigen::Vector3d residual;
    ASSERT_TRUE(cost->Evaluate(blocks.pointers.data(), residual.data(), nullptr));
    EXPECT_MATRIX_NEAR(residual, skeleton.markers[m].weight * (fk[m] - observed), 1e-12);
  }
}

// GradientChecker's per-entry relative test trips over entries that are zero up to round-off
// (1e-17 against 1e-17), so the comparison here is per block, relative to the block's size, in
// the tangent spaces of the manifolds.
void ExpectJacobiansMatch(const ceres::CostFunction& cost,
                          const std::vector<const ceres::Manifold*>& manifolds,
                          double const* const* parameters, const std::string& what) {
  ceres::NumericDiffOptions numeric;
  ceres::GradientChecker checker(&cost, &manifolds, numeric);
  ceres::GradientChecker::ProbeResults results;
  checker.Probe(parameters, 1e-7, &results);
  ASSERT_TRUE(results.return_value) << what;
  ASSERT_EQ(results.local_jacobians.size(), manifolds.size());
  for (size_t i = 0; i < manifolds.size(); ++i) {
    const double scale = std::max(1.0, results.local_numeric_jacobians[i].norm());
    EXPECT_LT((results.local_jacobians[i] - results.local_numeric_jacobians[i]).norm(),
              1e-7 * scale)
        << what << ", block " << i << "\n"
        << results.error_log;
  }
}

void ExpectGradientsMatch(const Skeleton& skeleton, const SkeletonPose& pose, int marker) {
  const Eigen::Vector3d observed(0.3, 0.1, 1.1);
  const auto cost = MakeMarkerCost(skeleton, marker, observed.data());
  Blocks blocks = MakeBlocks(skeleton, pose, marker);
  ceres::EigenQuaternionManifold quaternion;
  std::vector<const ceres::Manifold*> manifolds(blocks.pointers.size(), &quaternion);
  manifolds[0] = nullptr;
  ExpectJacobiansMatch(*cost, manifolds, blocks.pointers.data(),
                       "marker " + skeleton.markers[marker].name);
}

TEST(MarkerCost, AutomaticJacobianMatchesNumericDifferentiation) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(12);
  for (int trial = 0; trial < 3; ++trial) {
    const SkeletonPose pose = testing::RandomPose(skeleton, rng);
    for (size_t m = 0; m < skeleton.markers.size(); ++m)
      ExpectGradientsMatch(skeleton, pose, static_cast<int>(m));
  }
}

// A chain longer than kMaxFixedMarkerChain goes through DynamicAutoDiffCostFunction.
TEST(MarkerCost, LongChainsUseTheDynamicCostAndAgree) {
  Skeleton skeleton;
  skeleton.segments.push_back({"s0", -1, Eigen::Vector3d(0, 0, 1)});
  for (int i = 1; i < kMaxFixedMarkerChain + 4; ++i)
    skeleton.segments.push_back(
        {"s" + std::to_string(i), i - 1, Eigen::Vector3d(0.05, 0.01 * i, 0.02)});
  skeleton.markers.push_back({"tip", static_cast<int>(skeleton.segments.size()) - 1,
                              Eigen::Vector3d(0.03, 0.02, 0.01), 2.0});
  ASSERT_EQ(skeleton.Check(), "");
  std::mt19937 rng(13);
  const SkeletonPose pose = testing::RandomPose(skeleton, rng, 0.5);
  const Eigen::Vector3d observed(0.0, 0.0, 0.0);
  const auto cost = MakeMarkerCost(skeleton, 0, observed.data());
  Blocks blocks = MakeBlocks(skeleton, pose, 0);
  Eigen::Vector3d residual;
  ASSERT_TRUE(cost->Evaluate(blocks.pointers.data(), residual.data(), nullptr));
  EXPECT_MATRIX_NEAR(residual, 2.0 * MarkerPositions(skeleton, pose)[0], 1e-12);
  ExpectGradientsMatch(skeleton, pose, 0);
}

TEST(RotationPriorCost, IsTheScaledRotationVectorOfTheErrorAndDifferentiates) {
  std::mt19937 rng(14);
  const Eigen::Quaterniond target = testing::RandomRotation(rng, M_PI);
  const Eigen::Vector3d delta(0.01, -0.02, 0.005);  // radians, small
  const Eigen::Quaterniond q =
      target * Eigen::Quaterniond(Eigen::AngleAxisd(delta.norm(), delta.normalized()));
  const double stiffness = 0.003;
  const auto cost = RotationPriorCost::Create(stiffness, target.coeffs().data());
  // -q is the same rotation: the residual must not change.
  for (const double sign : {1.0, -1.0}) {
    Eigen::Vector4d x = sign * q.coeffs();
    const double* parameters[] = {x.data()};
    Eigen::Vector3d residual;
    ASSERT_TRUE(cost->Evaluate(parameters, residual.data(), nullptr));
    EXPECT_MATRIX_NEAR(residual, stiffness * delta, 1e-8);
  }
  Eigen::Vector4d x = q.coeffs();
  const double* parameters[] = {x.data()};
  ceres::EigenQuaternionManifold quaternion;
  ExpectJacobiansMatch(*cost, {&quaternion}, parameters, "rotation prior");
}

}  // namespace
}  // namespace hamilton
