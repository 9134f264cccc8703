#include "solve/joint_limit_cost.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

Eigen::Vector3d Residual(const IkJointLimit& limit, const Eigen::Quaterniond& q) {
  const std::unique_ptr<ceres::CostFunction> cost = JointLimitCost::Create(2.0, limit);
  const double* parameters[] = {q.coeffs().data()};
  Eigen::Vector3d r;
  EXPECT_TRUE(cost->Evaluate(parameters, r.data(), nullptr));
  return r;
}

TEST(TaitBryanAngles, AgreeWithTheEulerModuleInEverySequence) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const char* name : {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}) {
    const EulerSequence seq = EulerSequence::Parse(name);
    for (int i = 0; i < 20; ++i) {
      const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      const Eigen::Vector3d ours = TaitBryanAngles<double>(q.toRotationMatrix(), seq.axes);
      EXPECT_LT((ours - EulerFromQuaternion(q, seq)).norm(), 1e-9) << name;
    }
  }
}

TEST(JointLimitCost, ZeroInsideLinearResidualOutside) {
  IkJointLimit limit;
  limit.sequence = "YXZ";
  limit.min_rad = Eigen::Vector3d(-10, -20, -30) * kDeg;
  limit.max_rad = Eigen::Vector3d(100, 20, 30) * kDeg;
  ASSERT_EQ(limit.Check(), "");
  const EulerSequence seq = EulerSequence::Parse("YXZ");
  const Eigen::Vector3d inside = Residual(limit, QuaternionFromEuler({50 * kDeg, 0, 0}, seq));
  EXPECT_EQ(inside, Eigen::Vector3d::Zero());
  // 10 degrees beyond the flexion maximum, 5 below the rotation minimum: stiffness times excess.
  const Eigen::Vector3d outside =
      Residual(limit, QuaternionFromEuler({110 * kDeg, 0, -35 * kDeg}, seq));
  EXPECT_NEAR(outside[0], 2.0 * 10 * kDeg, 1e-9);
  EXPECT_NEAR(outside[1], 0.0, 1e-12);
  EXPECT_NEAR(outside[2], -2.0 * 5 * kDeg, 1e-9);
}

TEST(JointLimitCost, AnglesAreBetweenTheAnatomicalFrames) {
  // Parent and segment axes turned by 90 degrees about z: the identity joint rotation is then a
  // 90 degree joint angle about z, beyond a 30 degree limit.
  IkJointLimit limit;
  limit.parent_axes = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  limit.min_rad = Eigen::Vector3d::Constant(-30 * kDeg);
  limit.max_rad = Eigen::Vector3d::Constant(30 * kDeg);
  const Eigen::Vector3d r = Residual(limit, Eigen::Quaterniond::Identity());
  EXPECT_NEAR(r[2], -2.0 * 60 * kDeg, 1e-9);
}

TEST(IkJointLimit, CheckRejectsBadLimits) {
  IkJointLimit limit;
  limit.sequence = "ZXZ";
  EXPECT_NE(limit.Check(), "");
  limit.sequence = "yxz";
  EXPECT_NE(limit.Check(), "");
  limit.sequence = "YXZ";
  limit.min_rad[1] = 1.0;
  limit.max_rad[1] = 0.0;
  EXPECT_NE(limit.Check(), "");
}

}  // namespace
}  // namespace hamilton
