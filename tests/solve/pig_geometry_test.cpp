#include "solve/pig_geometry.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <gtest/gtest.h>

#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kTol = 1e-12;  // round-off of a few products of metre-sized numbers

Eigen::Vector3d Random(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(PigGeometry, ChordCentreIsAtTheOffsetNormalToTheProximalCentreInThePlane) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Vector3d knee = Random(rng), hip = knee + Eigen::Vector3d(0.01, 0.02, 0.4);
    const Eigen::Vector3d wand = knee + Random(rng) * 0.2;
    const double offset = 0.06;
    const Eigen::Vector3d j = ChordJointCentre(offset, knee, hip, wand);
    EXPECT_NEAR((j - knee).norm(), offset, kTol);
    EXPECT_NEAR((j - knee).dot(j - hip), 0.0, kTol);
    const Eigen::Vector3d normal = (hip - knee).cross(wand - knee).normalized();
    EXPECT_NEAR((j - knee).dot(normal), 0.0, kTol);  // in the plane of the three markers
    // On the side away from the wand.
    const Eigen::Vector3d x = (hip - knee).normalized();
    const Eigen::Vector3d wand_side = (wand - knee) - x * x.dot(wand - knee);
    EXPECT_LT((j - knee).dot(wand_side), 0.0);
  }
}

TEST(PigGeometry, AxesFollowTheOrderAndAreRightHanded) {
  const Eigen::Vector3d p1(0, 0, 0), p2(0, 1, 0), p3(0.2, 0.3, 1);
  for (const char* order : {"XYZ", "XZY", "YZX", "YXZ", "ZXY", "ZYX", "ZXiY", "ZYiX", "YZiX"}) {
    const AxesOrder o = AxesOrder::Parse(order);
    const Eigen::Matrix3d r = AxesFromPoints(p1, p2, p3, o);
    EXPECT_NEAR((r.transpose() * r - Eigen::Matrix3d::Identity()).norm(), 0.0, kTol) << order;
    EXPECT_NEAR(r.determinant(), 1.0, kTol) << order;
    EXPECT_NEAR(r.col(o.first).dot(Eigen::Vector3d::UnitY()), 1.0, kTol) << order;
    const Eigen::Vector3d a2 = Eigen::Vector3d::UnitY().cross(p3).normalized();
    EXPECT_NEAR(r.col(o.second).dot(a2), o.negate_second ? -1.0 : 1.0, kTol) << order;
  }
  EXPECT_THROW(AxesOrder::Parse("XXY"), std::invalid_argument);
  EXPECT_THROW(AxesOrder::Parse("XiYZ"), std::invalid_argument);
}

TEST(PigGeometry, DavisHipCentresAreMirrorImages) {
  DavisHipInput in{0.8, 0.05448, 0.1999, 0.008};
  const Eigen::Vector3d l = DavisHipCentreInPelvis(in, true), r = DavisHipCentreInPelvis(in, false);
  EXPECT_NEAR(l.x(), r.x(), kTol);
  EXPECT_NEAR(l.y(), -r.y(), kTol);
  EXPECT_NEAR(l.z(), r.z(), kTol);
  EXPECT_GT(l.y(), 0.0);  // the left hip is on the pelvis's +y side
  EXPECT_LT(l.x(), 0.0);  // behind and below the ASIS
  EXPECT_LT(l.z(), 0.0);
  EXPECT_NEAR(AsisTrochanterFromLegLength(0.8), 0.05448, kTol);
}

}  // namespace
}  // namespace hamilton
