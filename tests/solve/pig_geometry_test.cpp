#include "solve/pig_geometry.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include <gtest/gtest.h>

#include "tests/solve/pig_testing.h"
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

// A knee marker, a hip 0.4 m above it and a thigh wand 0.1-0.2 m from the bone axis (farther
// than the circle of centres, 0.06 m: a real wand's layout).
struct Limb {
  Eigen::Vector3d marker, top, wand;
};
Limb RandomLimb(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Limb l;
  l.marker = Random(rng);
  l.top = l.marker + Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.4);
  const Eigen::Vector3d axis = (l.top - l.marker).normalized();
  const Eigen::Vector3d side = axis.cross(Random(rng)).normalized();
  l.wand = l.marker + axis * (0.1 + 0.1 * u(rng)) + side * (0.15 + 0.05 * u(rng));
  return l;
}

TEST(PigGeometry, RotatedChordCentreHasTheOffsetTheRightAngleAndTheAskedPlaneAngle) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> rotation(-0.6, 0.6);
  for (int trial = 0; trial < 200; ++trial) {
    const Limb l = RandomLimb(rng);
    const double offset = 0.06, beta = rotation(rng);
    const Eigen::Vector3d j = ChordJointCentre(offset, l.marker, l.top, l.wand, beta);
    EXPECT_NEAR((j - l.marker).norm(), offset, kTol);
    EXPECT_NEAR((j - l.marker).dot(j - l.top), 0.0, kTol);
    EXPECT_NEAR(testing::ChordPlaneAngle(j, l.marker, l.top, l.wand), beta, 1e-10)
        << "trial " << trial;
  }
}

TEST(PigGeometry, RotatedChordReducesToTheChordAtZeroAndIsContinuous) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 50; ++trial) {
    const Limb l = RandomLimb(rng);
    const Eigen::Vector3d j0 = ChordJointCentre(0.06, l.marker, l.top, l.wand);
    EXPECT_NEAR(testing::ChordPlaneAngle(j0, l.marker, l.top, l.wand), 0.0, 1e-12);
    // A tiny rotation moves the centre by about offset x rotation, not to another solution.
    const Eigen::Vector3d j = ChordJointCentre(0.06, l.marker, l.top, l.wand, 1e-7);
    EXPECT_LT((j - j0).norm(), 0.06 * 2e-7);
    EXPECT_GT((j - j0).norm(), 0.0);
  }
}

// The ankle ab/adduction offset (pyCGM2's _rotateAjc): the centre turns about the marker, in the
// plane of the bone axis and the marker, by the asked angle; 0 is the identity.
TEST(PigGeometry, AbAddRotationTurnsTheCentreAboutTheMarkerInTheFrontalPlane) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 50; ++trial) {
    const Limb l = RandomLimb(rng);
    const Eigen::Vector3d j = ChordJointCentre(0.04, l.marker, l.top, l.wand);
    EXPECT_EQ(AbAddRotatedCentre(j, l.top, l.marker, 0.0), j);
    const double angle = 0.2 * (trial % 5 - 2);
    const Eigen::Vector3d r = AbAddRotatedCentre(j, l.top, l.marker, angle);
    EXPECT_NEAR((r - l.marker).norm(), (j - l.marker).norm(), kTol);
    const Eigen::Vector3d axis = (l.top - j).normalized().cross((l.marker - j).normalized());
    EXPECT_NEAR((r - j).dot(axis), 0.0, kTol);  // it stays in the plane of the axis and marker
    const Eigen::Vector3d a = j - l.marker, b = r - l.marker;
    EXPECT_NEAR(std::atan2(a.cross(b).dot(axis.normalized()), a.dot(b)), angle, 1e-9);
  }
}

// Vicon's own construction (VCMJointCentre as pyCGM2 transcribes it, Model/modelDecorator.py,
// which solves a quadratic instead of iterating), run in Python on these numbers (metres,
// beta = 15 degrees): an independent implementation of the same definition.
TEST(PigGeometry, RotatedChordMatchesVicons) {
  const Eigen::Vector3d marker(0.05, 0.0, 0.5), top(0.0, 0.0, 0.95), wand(0.07, 0.03, 0.7);
  const Eigen::Vector3d j = ChordJointCentre(0.06, marker, top, wand, 15.0 * M_PI / 180.0);
  const Eigen::Vector3d vicon(0.019790492692706503, -0.05163162417953998, 0.5046433880769674);
  EXPECT_LT((j - vicon).norm(), 1e-12);
  const Eigen::Vector3d minus = ChordJointCentre(0.06, marker, top, wand, -30.0 * M_PI / 180.0);
  const Eigen::Vector3d vicon_minus(-0.008357580123859919, 0.013859838324548235,
                                    0.5015158244306822);
  EXPECT_LT((minus - vicon_minus).norm(), 1e-12);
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
