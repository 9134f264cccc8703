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

}  // namespace
}  // namespace hamilton
