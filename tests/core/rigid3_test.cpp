#include "core/rigid3.h"

#include <gtest/gtest.h>

#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(Rigid3d, InverseComposesToIdentity) {
  const Rigid3d b_from_a(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.1, -0.4, 2.0));
  const Rigid3d identity = b_from_a * b_from_a.Inverse();
  EXPECT_NEAR(identity.rotation.angularDistance(Eigen::Quaterniond::Identity()), 0.0, 1e-12);
  EXPECT_MATRIX_NEAR(identity.translation, Eigen::Vector3d::Zero(), 1e-12);
  const Eigen::Vector3d point_in_a(0.3, 0.2, -1.0);
  EXPECT_MATRIX_NEAR(b_from_a.Inverse() * (b_from_a * point_in_a), point_in_a, 1e-12);
}

TEST(Rigid3d, CompositionAppliesRightOperandFirst) {
  const Rigid3d c_from_b(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())),
                         Eigen::Vector3d(1, 0, 0));
  const Rigid3d b_from_a(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 1));
  const Eigen::Vector3d p(1, 0, 0);
  EXPECT_MATRIX_NEAR((c_from_b * b_from_a) * p, c_from_b * (b_from_a * p), 1e-12);
  EXPECT_MATRIX_NEAR((c_from_b * b_from_a) * p, Eigen::Vector3d(1, 1, 1), 1e-12);
}

TEST(Rigid3d, SkewIsTheCrossProduct) {
  const Eigen::Vector3d v(0.3, -1.2, 2.5), w(-0.7, 0.4, 1.1);
  EXPECT_MATRIX_NEAR(Skew(v) * w, v.cross(w), 1e-15);
  EXPECT_MATRIX_NEAR(Skew(v).transpose(), -Skew(v), 0.0);
}

TEST(Rigid3d, EssentialMatrixHoldsTheEpipolarConstraint) {
  const Rigid3d b_from_a(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.2, 1, -0.3).normalized())),
      Eigen::Vector3d(-1.5, 0.2, 0.4));
  const Eigen::Matrix3d E = EssentialMatrix(b_from_a);
  for (const Eigen::Vector3d& in_a : {Eigen::Vector3d(0.1, 0.2, 3.0),
                                      Eigen::Vector3d(-0.8, 0.5, 4.5), Eigen::Vector3d(1, 1, 2)}) {
    const Eigen::Vector3d in_b = b_from_a * in_a;
    const Eigen::Vector3d xa = in_a / in_a.z(), xb = in_b / in_b.z();
    EXPECT_NEAR(xb.dot(E * xa), 0.0, 1e-14);
    // Off the epipolar line: not zero.
    EXPECT_GT(std::abs((xb + Eigen::Vector3d(0.05, 0.0, 0.0)).dot(E * xa)), 1e-4);
  }
}

}  // namespace
}  // namespace hamilton
