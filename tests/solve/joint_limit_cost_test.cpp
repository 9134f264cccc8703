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

IkJointLimit SwingTwistLimit() {
  IkJointLimit limit;
  limit.kind = IkJointLimit::Kind::kSwingTwist;
  limit.twist_axis = 2;
  limit.swing_max_rad = 40 * kDeg;
  limit.twist_min_rad = -20 * kDeg;
  limit.twist_max_rad = 30 * kDeg;
  return limit;
}

TEST(JointLimitCost, SwingTwistIsZeroInsideTheConeAndRangeLinearOutside) {
  const IkJointLimit limit = SwingTwistLimit();
  ASSERT_EQ(limit.Check(), "");
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Quaterniond twist(Eigen::AngleAxisd(25 * kDeg, z));
  // A 35 degree swing in any direction, with a 25 degree twist: inside.
  for (const double heading : {0.0, 1.0, 2.5, 4.0}) {
    const Eigen::Vector3d across(std::cos(heading), std::sin(heading), 0.0);
    const Eigen::Quaterniond swing(Eigen::AngleAxisd(35 * kDeg, across));
    EXPECT_EQ(Residual(limit, swing * twist), Eigen::Vector3d::Zero()) << heading;
    // 50 degrees of swing is 10 beyond the cone, whatever the direction; twist 25 - 60 = -35 is
    // 15 below its range.
    const Eigen::Quaterniond wide(Eigen::AngleAxisd(50 * kDeg, across));
    const Eigen::Quaterniond back(Eigen::AngleAxisd(-35 * kDeg, z));
    const Eigen::Vector3d r = Residual(limit, wide * back);
    EXPECT_NEAR(r[0], 2.0 * 10 * kDeg, 1e-9) << heading;
    EXPECT_NEAR(r[1], -2.0 * 15 * kDeg, 1e-9) << heading;
    EXPECT_EQ(r[2], 0.0);
    // q and -q: the same rotation, the same residual.
    const Eigen::Quaterniond q = wide * back;
    EXPECT_LT((Residual(limit, Eigen::Quaterniond(-q.coeffs())) - r).norm(), 1e-15);
  }
}

TEST(JointLimitCost, SwingTwistIsAboutTheSegmentsAnatomicalAxis) {
  // The segment's anatomical z is its frame's x: a rotation about the frame's x is pure twist,
  // whatever the parent's axes.
  IkJointLimit limit = SwingTwistLimit();
  limit.axes = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  limit.parent_axes =
      Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Eigen::Quaterniond about_x(Eigen::AngleAxisd(50 * kDeg, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d r = Residual(limit, about_x);
  EXPECT_NEAR(r[0], 0.0, 1e-12);
  EXPECT_NEAR(r[1], 2.0 * 20 * kDeg, 1e-9);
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
  IkJointLimit cone = SwingTwistLimit();
  cone.sequence = "ZXZ";  // not used by a swing-twist limit
  EXPECT_EQ(cone.Check(), "");
  cone.swing_max_rad = 0.0;
  EXPECT_NE(cone.Check(), "");
  cone = SwingTwistLimit();
  cone.twist_min_rad = 1.0;
  cone.twist_max_rad = 0.5;
  EXPECT_NE(cone.Check(), "");
  cone = SwingTwistLimit();
  cone.twist_axis = 3;
  EXPECT_NE(cone.Check(), "");
}

}  // namespace
}  // namespace hamilton
