// The analytic Jacobians of the kinematic chain (solve/chain_jacobian.h) against Ceres: the
// automatic derivatives of the Ceres IK's own cost functors (solve/marker_cost.h,
// solve/joint_limit_cost.h) carried into the same tangent space, and Ceres's GradientChecker
// (numeric differentiation on EigenQuaternionManifold).
#include "solve/chain_jacobian.h"

#include <memory>
#include <random>
#include <string>
#include <vector>

#include <ceres/gradient_checker.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include "solve/marker_cost.h"
#include "tests/solve/solve_testing.h"
#include "tests/solve/tangent_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

using testing::ToWorldTangent;

ChainFrames Frames(const Skeleton& skeleton, const SkeletonPose& pose) {
  ChainFrames frames;
  ComputeChainFrames(skeleton, pose.root_translation, pose.rotations, &frames);
  return frames;
}

// The analytic marker Jacobian as a Ceres cost in MakeMarkerCost's layout ([t, q_chain...], r = p -
// y), ambient Jacobians J_w (2 R_wp) P^T, so that GradientChecker, which multiplies by P
// (orthonormal columns), sees J_w (2 R_wp): ours in Ceres's tangent.
class AnalyticMarkerCost : public ceres::CostFunction {
 public:
  AnalyticMarkerCost(const Skeleton& skeleton, int marker, const Eigen::Vector3d& observed)
      : skeleton_(skeleton),
        marker_(marker),
        chain_(SegmentChain(skeleton, skeleton.markers[marker].segment)),
        observed_(observed) {
    set_num_residuals(3);
    mutable_parameter_block_sizes()->push_back(3);
    for (size_t i = 0; i < chain_.size(); ++i) mutable_parameter_block_sizes()->push_back(4);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    SkeletonPose pose = SkeletonPose::Rest(skeleton_);
    pose.root_translation = Eigen::Map<const Eigen::Vector3d>(parameters[0]);
    for (size_t i = 0; i < chain_.size(); ++i)
      pose.rotations[chain_[i]] =
          Eigen::Map<const Eigen::Quaterniond>(parameters[1 + i]).normalized();
    const ChainFrames frames = Frames(skeleton_, pose);
    Eigen::Vector3d p;
    const Eigen::MatrixXd j = MarkerJacobian(skeleton_, frames, marker_, &p);
    Eigen::Map<Eigen::Vector3d>{residuals} = p - observed_;
    if (jacobians == nullptr) return true;
    if (jacobians[0] != nullptr)
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>{jacobians[0]} = j.leftCols<3>();
    for (size_t i = 0; i < chain_.size(); ++i) {
      if (jacobians[1 + i] == nullptr) continue;
      const int s = chain_[i];
      Eigen::Matrix<double, 4, 3, Eigen::RowMajor> plus;
      ceres::EigenQuaternionManifold().PlusJacobian(pose.rotations[s].coeffs().data(), plus.data());
      Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>>{jacobians[1 + i]} =
          j.middleCols<3>(3 + 3 * i) * 2.0 * frames.ParentRotation(skeleton_, s) * plus.transpose();
    }
    return true;
  }

 private:
  const Skeleton& skeleton_;
  const int marker_;
  const std::vector<int> chain_;
  const Eigen::Vector3d observed_;
};

TEST(ChainFrames, AgreeWithForwardKinematics) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(21);
  const SkeletonPose pose = testing::RandomPose(skeleton, rng);
  const ChainFrames frames = Frames(skeleton, pose);
  const std::vector<Rigid3d> fk = ForwardKinematics(skeleton, pose);
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    EXPECT_MATRIX_NEAR(frames.world_from_segment[s], fk[s].rotation.toRotationMatrix(), 1e-12);
    EXPECT_MATRIX_NEAR(frames.origin_in_world[s], fk[s].translation, 1e-12);
  }
}

// The tangent space itself: a small world step of one segment turns its subtree about its origin.
TEST(ApplyWorldRotationStep, TurnsTheSubtreeAboutTheSegmentOrigin) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(22);
  const SkeletonPose pose = testing::RandomPose(skeleton, rng);
  const ChainFrames frames = Frames(skeleton, pose);
  const std::vector<Eigen::Vector3d> before = MarkerPositions(skeleton, pose);
  const int forearm = *skeleton.FindSegment("forearm_l");
  const Eigen::Vector3d w(1e-3, -2e-3, 0.5e-3);  // radians, world frame
  SkeletonPose turned = pose;
  turned.rotations[forearm] =
      ApplyWorldRotationStep(frames.ParentRotation(skeleton, forearm), w, pose.rotations[forearm]);
  const std::vector<Eigen::Vector3d> after = MarkerPositions(skeleton, turned);
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(w.norm(), w.normalized()));
  const Eigen::Vector3d& o = frames.origin_in_world[forearm];
  for (size_t m = 0; m < skeleton.markers.size(); ++m) {
    const int s = skeleton.markers[m].segment;
    const bool below = s == forearm || skeleton.segments[s].parent == forearm;  // forearm, hand
    const Eigen::Vector3d expected =
        below ? Eigen::Vector3d(o + turn * (before[m] - o)) : before[m];
    EXPECT_MATRIX_NEAR(after[m], expected, 1e-12) << skeleton.markers[m].name;
  }
}

TEST(MarkerJacobian, MatchesTheAutomaticDerivativesOfTheCeresMarkerCost) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(23);
  const Eigen::Vector3d observed(0.2, -0.1, 1.0);
  for (int trial = 0; trial < 3; ++trial) {
    const SkeletonPose pose = testing::RandomPose(skeleton, rng);
    const ChainFrames frames = Frames(skeleton, pose);
    for (int m = 0; m < static_cast<int>(skeleton.markers.size()); ++m) {
      const testing::MarkerCostValue theirs =
          testing::EvaluateMarkerCost(skeleton, m, observed, pose);
      const std::vector<int>& chain = theirs.chain;
      Eigen::Vector3d p;
      const Eigen::MatrixXd ours = MarkerJacobian(skeleton, frames, m, &p);
      ASSERT_EQ(ours.cols(), static_cast<long>(3 * (chain.size() + 1)));
      EXPECT_MATRIX_NEAR(p - observed, theirs.residual, 1e-12);
      EXPECT_MATRIX_NEAR(ours.leftCols<3>(), Eigen::Matrix3d(theirs.translation), 1e-12);
      for (size_t i = 0; i < chain.size(); ++i) {
        const Eigen::MatrixXd block = ToWorldTangent(theirs.rotations[i], pose.rotations[chain[i]],
                                                     frames.ParentRotation(skeleton, chain[i]));
        EXPECT_MATRIX_NEAR(ours.middleCols<3>(3 + 3 * i), block, 1e-12)
            << skeleton.markers[m].name << ", chain segment " << i;
      }
    }
  }
}

// GradientChecker's per-entry relative test trips over entries that are zero up to round-off, so
// the comparison is per block, relative to the block's size (as in marker_cost_test.cpp).
TEST(MarkerJacobian, PassesCeresGradientChecker) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(24);
  const SkeletonPose pose = testing::RandomPose(skeleton, rng);
  ceres::EigenQuaternionManifold quaternion;
  for (int m = 0; m < static_cast<int>(skeleton.markers.size()); ++m) {
    const AnalyticMarkerCost cost(skeleton, m, Eigen::Vector3d(0.3, 0.1, 1.1));
    const std::vector<int> chain = SegmentChain(skeleton, skeleton.markers[m].segment);
    std::vector<std::vector<double>> blocks = testing::MarkerCostBlocks(pose, chain);
    std::vector<const double*> parameters;
    for (auto& b : blocks) parameters.push_back(b.data());
    std::vector<const ceres::Manifold*> manifolds(parameters.size(), &quaternion);
    manifolds[0] = nullptr;
    ceres::GradientChecker checker(&cost, &manifolds, ceres::NumericDiffOptions());
    ceres::GradientChecker::ProbeResults results;
    checker.Probe(parameters.data(), 1e-7, &results);
    ASSERT_TRUE(results.return_value);
    for (size_t i = 0; i < parameters.size(); ++i) {
      const double scale = std::max(1.0, results.local_numeric_jacobians[i].norm());
      EXPECT_LT((results.local_jacobians[i] - results.local_numeric_jacobians[i]).norm(),
                1e-7 * scale)
          << skeleton.markers[m].name << ", block " << i << "\n"
          << results.error_log;
    }
  }
}

TEST(RotationPriorResidual, MatchesTheCeresPriorAndItsAutomaticDerivative) {
  std::mt19937 rng(25);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::Quaterniond target = testing::RandomRotation(rng, M_PI);
    const Eigen::Matrix3d parent = testing::RandomRotation(rng, M_PI).toRotationMatrix();
    // Near the target and (trial odd) on the far side of the sign switch.
    Eigen::Quaterniond q = target * testing::RandomRotation(rng, 0.3);
    if (trial % 2 == 1) q.coeffs() = -q.coeffs();
    const testing::QuaternionCostValue theirs = testing::EvaluateQuaternionCost(
        *RotationPriorCost::Create(0.03, target.coeffs().data()), q);
    Eigen::Vector3d ours;
    Eigen::Matrix3d jacobian;
    RotationPriorResidual(0.03, target, parent, q, &ours, &jacobian);
    EXPECT_MATRIX_NEAR(ours, theirs.residual, 1e-12);
    EXPECT_MATRIX_NEAR(jacobian, ToWorldTangent(theirs.ambient, q, parent), 1e-12);
  }
}

TEST(JointLimitResidual, MatchesTheCeresLimitAndItsAutomaticDerivative) {
  IkJointLimit limit;
  limit.segment = 1;
  limit.sequence = "YXZ";
  limit.min_rad = Eigen::Vector3d(0.0, -10.0, -20.0) * kDeg;
  limit.max_rad = Eigen::Vector3d(120.0, 10.0, 20.0) * kDeg;
  std::mt19937 rng(26);
  limit.parent_axes = testing::RandomRotation(rng, M_PI).toRotationMatrix();
  limit.axes = testing::RandomRotation(rng, M_PI).toRotationMatrix();
  ASSERT_EQ(limit.Check(), "");
  const JointLimitCost functor(1.0, limit);
  const auto cost = JointLimitCost::Create(1.0, limit);
  int outside = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond q = testing::RandomRotation(rng, M_PI);
    const Eigen::Matrix3d parent = testing::RandomRotation(rng, M_PI).toRotationMatrix();
    const testing::QuaternionCostValue theirs = testing::EvaluateQuaternionCost(*cost, q);
    Eigen::Vector3d ours;
    Eigen::Matrix3d jacobian;
    const bool active = JointLimitResidual(functor, parent, q, &ours, &jacobian);
    EXPECT_EQ(active, !theirs.residual.isZero(0.0));
    outside += active;
    EXPECT_MATRIX_NEAR(ours, theirs.residual, 1e-12);
    EXPECT_MATRIX_NEAR(jacobian, ToWorldTangent(theirs.ambient, q, parent), 1e-10);
  }
  EXPECT_GT(outside, 10);  // random rotations mostly break a limit this tight
}

IkJointLimit RandomSwingTwistLimit(std::mt19937& rng, int axis) {
  IkJointLimit limit;
  limit.kind = IkJointLimit::Kind::kSwingTwist;
  limit.segment = 1;
  limit.twist_axis = axis;
  limit.swing_max_rad = 50.0 * kDeg;
  limit.twist_min_rad = -40.0 * kDeg;
  limit.twist_max_rad = 30.0 * kDeg;
  limit.parent_axes = testing::RandomRotation(rng, M_PI).toRotationMatrix();
  limit.axes = testing::RandomRotation(rng, M_PI).toRotationMatrix();
  return limit;
}

// The analytic swing-twist Jacobian against the Ceres functor's automatic derivative and against
// central differences of the residual along the tangent step itself; q and -q alike.
TEST(SwingTwistLimitResidual, MatchesTheCeresLimitItsAutomaticAndNumericDerivatives) {
  std::mt19937 rng(27);
  int swing_out = 0, twist_out = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const IkJointLimit limit = RandomSwingTwistLimit(rng, axis);
    ASSERT_EQ(limit.Check(), "");
    const JointLimitCost functor(1.0, limit);
    const auto cost = JointLimitCost::Create(1.0, limit);
    for (int trial = 0; trial < 40; ++trial) {
      Eigen::Quaterniond q = testing::RandomRotation(rng, M_PI);
      if (trial % 2 == 1) q.coeffs() = -q.coeffs();
      const Eigen::Matrix3d parent = testing::RandomRotation(rng, M_PI).toRotationMatrix();
      const testing::QuaternionCostValue theirs = testing::EvaluateQuaternionCost(*cost, q);
      Eigen::Vector3d ours, minus;
      Eigen::Matrix3d jacobian, minus_jacobian;
      const bool active = JointLimitResidual(functor, parent, q, &ours, &jacobian);
      EXPECT_EQ(active, !theirs.residual.isZero(0.0));
      swing_out += ours[0] != 0.0;
      twist_out += ours[1] != 0.0;
      EXPECT_MATRIX_NEAR(ours, theirs.residual, 1e-12);
      EXPECT_MATRIX_NEAR(jacobian, ToWorldTangent(theirs.ambient, q, parent), 1e-9);
      const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
      JointLimitResidual(functor, parent, minus_q, &minus, &minus_jacobian);
      EXPECT_MATRIX_NEAR(minus, ours, 1e-14);
      EXPECT_MATRIX_NEAR(minus_jacobian, jacobian, 1e-12);
      constexpr double kH = 1e-6;
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d plus_r, minus_r;
        const Eigen::Vector3d step = kH * Eigen::Vector3d::Unit(c);
        JointLimitResidual(functor, parent, ApplyWorldRotationStep(parent, step, q), &plus_r,
                           nullptr);
        JointLimitResidual(functor, parent, ApplyWorldRotationStep(parent, -step, q), &minus_r,
                           nullptr);
        // Where the step crosses a limit the difference is one-sided: skip those columns.
        if ((plus_r[0] == 0.0) != (minus_r[0] == 0.0) || (plus_r[1] == 0.0) != (minus_r[1] == 0.0))
          continue;
        EXPECT_MATRIX_NEAR((plus_r - minus_r) / (2.0 * kH), jacobian.col(c), 1e-7);
      }
    }
  }
  EXPECT_GT(swing_out, 30);  // random rotations break the cone and the twist range often
  EXPECT_GT(twist_out, 30);
}

}  // namespace
}  // namespace hamilton
