// Swing-twist: recomposition, twist about the axis, swing perpendicular to it, the singular half
// turn, pure swings and pure twists.

#include "core/rotation/swing_twist.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/rotation/conversions.h"
#include "tests/core/rotation_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::QuatDistance;
using testing::RandomQuaternion;
constexpr double kPi = std::numbers::pi;

void ExpectValid(const Eigen::Quaterniond& q, const Eigen::Vector3d& axis, const SwingTwist& st) {
  const Eigen::Vector3d a = axis.normalized();
  EXPECT_MATRIX_NEAR((st.swing * st.twist).coeffs(), q.normalized().coeffs(), 1e-15);
  EXPECT_NEAR(st.swing.norm(), 1.0, 4e-16);
  EXPECT_NEAR(st.twist.norm(), 1.0, 4e-16);
  EXPECT_LE(st.twist.vec().cross(a).norm(), 4e-16);   // twist about the axis
  EXPECT_LE(std::abs(st.swing.vec().dot(a)), 1e-15);  // swing about a perpendicular axis
  EXPECT_GE(st.swing.w(), -1e-15);
  // The axis is carried by the swing alone.
  EXPECT_MATRIX_NEAR(st.swing * a, q.normalized() * a, 1e-15);
  // twist_angle is the twist's angle about +axis.
  EXPECT_GT(st.twist_angle, -kPi);
  EXPECT_LE(st.twist_angle, kPi);
  EXPECT_LT(QuatDistance(QuaternionFromAxisAngle(a, st.twist_angle), st.twist), 1e-15);
}

TEST(SwingTwist, RandomRotationsAndAxes) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Quaterniond q = RandomQuaternion(rng);
    const Eigen::Vector3d axis = 3.0 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    const SwingTwist st = DecomposeSwingTwist(q, axis);
    ExpectValid(q, axis, st);
    const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    EXPECT_NEAR(DecomposeSwingTwist(minus_q, axis).twist_angle, st.twist_angle, 1e-15);
  }
}

TEST(SwingTwist, PureTwistPureSwingAndIdentity) {
  const Eigen::Vector3d axis(0, 0, 1);
  const Eigen::Quaterniond twist = QuaternionFromAxisAngle(axis, 0.7);
  const SwingTwist a = DecomposeSwingTwist(twist, axis);
  EXPECT_LT(QuatDistance(a.swing, Eigen::Quaterniond::Identity()), 1e-16);
  EXPECT_NEAR(a.twist_angle, 0.7, 1e-15);
  const Eigen::Quaterniond swing = QuaternionFromAxisAngle(Eigen::Vector3d(1, 1, 0), 1.1);
  const SwingTwist b = DecomposeSwingTwist(swing, axis);
  EXPECT_LT(QuatDistance(b.twist, Eigen::Quaterniond::Identity()), 1e-16);
  EXPECT_EQ(b.twist_angle, 0.0);
  const SwingTwist c = DecomposeSwingTwist(swing * twist, axis);
  EXPECT_LT(QuatDistance(c.swing, swing), 1e-15);
  EXPECT_NEAR(c.twist_angle, 0.7, 1e-15);
  const SwingTwist identity = DecomposeSwingTwist(Eigen::Quaterniond::Identity(), axis);
  EXPECT_EQ(identity.twist_angle, 0.0);
  ExpectValid(Eigen::Quaterniond::Identity(), axis, identity);
  // A twist of -pi (i.e. pi) reports +pi.
  EXPECT_NEAR(DecomposeSwingTwist(QuaternionFromAxisAngle(axis, -kPi), axis).twist_angle, kPi,
              1e-15);
  EXPECT_THROW(DecomposeSwingTwist(swing, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(SwingTwist, SingularHalfTurnAndNearIt) {
  const Eigen::Vector3d axis(0, 1, 0);
  const Eigen::Quaterniond half_turn = QuaternionFromAxisAngle(Eigen::Vector3d(1, 0, 1), kPi);
  const SwingTwist st = DecomposeSwingTwist(half_turn, axis);
  EXPECT_EQ(st.twist.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(st.twist_angle, 0.0);
  ExpectValid(half_turn, axis, st);
  // Near the singularity the twist is ill-determined but the decomposition stays exact.
  for (const double eps : {1e-12, 1e-8, 1e-4}) {
    const Eigen::Quaterniond q = half_turn * QuaternionFromAxisAngle(axis, eps);
    ExpectValid(q, axis, DecomposeSwingTwist(q, axis));
  }
}

// SwingTwistAngles against the decomposition: the swing's angle and the twist's, for every axis.
TEST(SwingTwistAngles, AreTheDecompositionsAnglesAndTheSameForMinusQ) {
  std::mt19937 rng(2);
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Quaterniond q = RandomQuaternion(rng);
    const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
      const SwingTwist st = DecomposeSwingTwist(q, a);
      double swing = 0.0, twist = 0.0, minus_swing = 0.0, minus_twist = 0.0;
      SwingTwistAngles(q, axis, &swing, &twist);
      SwingTwistAngles(minus_q, axis, &minus_swing, &minus_twist);
      EXPECT_NEAR(twist, st.twist_angle, 1e-14);
      EXPECT_NEAR(swing, 2.0 * std::acos(std::min(1.0, st.swing.w())), 1e-7);  // acos near 1
      EXPECT_NEAR(std::cos(swing), (q * a).dot(a), 1e-14);  // the axis's angle to its image
      EXPECT_EQ(minus_swing, swing);
      EXPECT_EQ(minus_twist, twist);
    }
  }
}

TEST(SwingTwistAngles, NearIdentityHalfTurnsAndTheSingularity) {
  const int z = 2;
  double swing = 1.0, twist = 1.0;
  SwingTwistAngles(Eigen::Quaterniond::Identity(), z, &swing, &twist);
  EXPECT_EQ(swing, 0.0);
  EXPECT_EQ(twist, 0.0);
  for (const double eps : {1e-12, 1e-8, 1e-4}) {  // tiny angles come out exact, not as sqrt(eps)
    SwingTwistAngles(QuaternionFromAxisAngle(Eigen::Vector3d(1, 0, 0), eps), z, &swing, &twist);
    EXPECT_NEAR(swing, eps, 1e-15 * eps + 1e-20);
    EXPECT_EQ(twist, 0.0);
    SwingTwistAngles(QuaternionFromAxisAngle(Eigen::Vector3d(0, 0, 1), -eps), z, &swing, &twist);
    EXPECT_EQ(swing, 0.0);
    EXPECT_NEAR(twist, -eps, 1e-15 * eps);
  }
  // A half turn about the axis is a twist of pi (either sign of the quaternion), no swing.
  for (const double sign : {1.0, -1.0}) {
    const Eigen::Quaterniond half = QuaternionFromAxisAngle(Eigen::Vector3d(0, 0, 1), sign * kPi);
    SwingTwistAngles(half, z, &swing, &twist);
    EXPECT_NEAR(twist, kPi, 1e-15);
    EXPECT_NEAR(swing, 0.0, 1e-15);
  }
  // A half turn about a perpendicular axis: swing pi, twist 0 (the singular case), and near it
  // the swing stays near pi.
  SwingTwistAngles(QuaternionFromAxisAngle(Eigen::Vector3d(1, 1, 0), kPi), z, &swing, &twist);
  EXPECT_NEAR(swing, kPi, 1e-15);
  EXPECT_EQ(twist, 0.0);
  SwingTwistAngles(QuaternionFromAxisAngle(Eigen::Vector3d(1, 1, 0), kPi - 1e-6), z, &swing,
                   &twist);
  EXPECT_NEAR(swing, kPi - 1e-6, 1e-12);
}

}  // namespace
}  // namespace hamilton
