// Axis-angle, rotation matrix, rotation vector (log / exp), the sandwich q v q^-1 and hemisphere
// continuity: against scipy 1.10.1 and as round trips at identity, near identity, near pi and at
// random rotations.

#include "core/rotation/conversions.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "tests/core/rotation_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::QuatDistance;
using testing::RandomQuaternion;
constexpr double kPi = std::numbers::pi;

Eigen::Quaterniond Negated(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
}

TEST(Conversions, ScipyRandomRotations) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_rotation_vectors.json");
  const nlohmann::json data = testing::LoadJson(path);
  for (const auto& item : data["random_rotations"]) {
    const Eigen::Quaterniond q = testing::QuatFromXyzw(item["quat_xyzw"]);
    const Eigen::Matrix3d R = testing::Mat3(item["matrix"]);
    const Eigen::Vector3d rotvec = testing::Vec3(item["rotvec"]);
    // Matrix entries are sums of three products of unit-size numbers: a few ulp.
    EXPECT_MATRIX_NEAR(RotationMatrixFromQuaternion(q), R, 1e-15);
    EXPECT_MATRIX_NEAR(RotationMatrixFromQuaternion(Negated(q)), R, 1e-15);
    EXPECT_LT(QuatDistance(QuaternionFromRotationMatrix(R), q), 1e-15);
    // The rotation vector has norm up to pi: a relative 1e-15.
    EXPECT_MATRIX_NEAR(QuaternionLog(q), rotvec, 4e-15);
    EXPECT_MATRIX_NEAR(QuaternionLog(Negated(q)), rotvec, 4e-15);
    EXPECT_LT(QuatDistance(QuaternionExp(rotvec), q), 1e-15);
  }
}

TEST(Conversions, ScipySpecialRotationVectorsNearPiAndTiny) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_rotation_vectors.json");
  const nlohmann::json data = testing::LoadJson(path);
  for (const auto& item : data["special_rotvec"]) {
    const Eigen::Vector3d in = testing::Vec3(item["rotvec_in"]);
    const Eigen::Quaterniond q = testing::QuatFromXyzw(item["quat_xyzw"]);
    const Eigen::Matrix3d R = testing::Mat3(item["matrix"]);
    const Eigen::Vector3d out = testing::Vec3(item["rotvec_out"]);
    const Eigen::Quaterniond got = QuaternionExp(in);
    // Component-wise, not up to sign: exp must keep w = cos(theta/2) even at 1e-12 rad.
    EXPECT_MATRIX_NEAR(got.coeffs(), q.coeffs(), 2e-16);
    EXPECT_MATRIX_NEAR(RotationMatrixFromQuaternion(q), R, 1e-15);
    // Relative accuracy of the log, also for the 1e-12 and 1e-8 rad vectors.
    EXPECT_LE((QuaternionLog(q) - out).norm(), 4e-16 * out.norm() + 1e-300) << out.transpose();
    EXPECT_LT(QuatDistance(QuaternionFromRotationMatrix(R), q), 1e-15);
  }
}

TEST(Conversions, ScipyLiterals) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_test_rotation_literals.json");
  const nlohmann::json data = testing::LoadJson(path);
  for (const auto& item : data["quat_to_matrix"]) {  // exact small numbers
    const Eigen::Quaterniond q = testing::QuatFromXyzw(item["quat"]);
    EXPECT_MATRIX_NEAR(RotationMatrixFromQuaternion(q), testing::Mat3(item["matrix"]), 4e-16);
  }
  for (const auto& item : data["quat_normalize"]) {
    const Eigen::Quaterniond q = testing::QuatFromXyzw(item["quat"]);
    EXPECT_MATRIX_NEAR(q.coeffs(), testing::QuatFromXyzw(item["normalized"]).coeffs(), 2e-16);
  }
  // The literals below have 7 decimals; scipy asserts them at decimal = 6 (1.5e-6).
  for (const auto& item : data["matrix_to_quat"]) {
    const Eigen::Quaterniond q = QuaternionFromRotationMatrix(testing::Mat3(item["matrix"]));
    EXPECT_LT(QuatDistance(q, testing::QuatFromXyzw(item["quat"])), 1.5e-6);
  }
  for (const auto& item : data["rotvec_to_quat"]) {
    const Eigen::Vector3d rotvec = testing::Vec3(item["rotvec"]);
    const Eigen::Quaterniond q = QuaternionExp(rotvec);
    if (!item.contains("quat")) {  // scipy's small-angle case: xyz ~ rotvec / 2, w ~ 1 (rtol 1e-7)
      EXPECT_MATRIX_NEAR(q.vec(), 0.5 * rotvec, 1e-7 * 0.5 * rotvec.norm());
      EXPECT_NEAR(q.w(), 1.0, 1e-7);
      continue;
    }
    EXPECT_LT(QuatDistance(q, testing::QuatFromXyzw(item["quat"])), 1.5e-6);
  }
  for (const auto& item : data["quat_to_rotvec"]) {
    const Eigen::Vector3d r = QuaternionLog(testing::QuatFromXyzw(item["quat"]));
    EXPECT_MATRIX_NEAR(r, testing::Vec3(item["rotvec"]), 1.5e-6);
  }
  for (const auto& item : data["apply"]) {  // integer matrices: exact
    const Eigen::Quaterniond q = QuaternionFromRotationMatrix(testing::Mat3(item["matrix"]));
    const Eigen::Vector3d v = testing::Vec3(item["v"]);
    EXPECT_MATRIX_NEAR(RotateVector(q, v), testing::Vec3(item["Rv"]), 4e-15);
    EXPECT_MATRIX_NEAR(RotateVector(q.conjugate(), v), testing::Vec3(item["RTv"]), 4e-15);
  }
  for (const auto& item : data["magnitude"]) {
    const Eigen::Quaterniond q = testing::QuatFromXyzw(item["quat"]);
    EXPECT_NEAR(AxisAngleFromQuaternion(q).angle, item["angle"].get<double>(), 1e-15);
    EXPECT_NEAR(AngularDistance(Eigen::Quaterniond::Identity(), q), item["angle"].get<double>(),
                1e-15);
  }
}

TEST(Conversions, ScipyCompositionAndApply) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_rotation_vectors.json");
  const nlohmann::json data = testing::LoadJson(path);
  const auto& c = data["compose"];
  for (size_t n = 0; n < c["A_xyzw"].size(); ++n) {
    const Eigen::Quaterniond a = testing::QuatFromXyzw(c["A_xyzw"][n]);
    const Eigen::Quaterniond b = testing::QuatFromXyzw(c["B_xyzw"][n]);
    // C = A * B applies B first.
    EXPECT_LT(QuatDistance(a * b, testing::QuatFromXyzw(c["C_xyzw"][n])), 1e-15);
    const Eigen::Vector3d v = testing::Vec3(c["v"][n]);
    const double scale = 1e-15 * std::max(1.0, v.norm());
    EXPECT_MATRIX_NEAR(RotateVector(a, v), testing::Vec3(c["A_apply_v"][n]), 4 * scale);
    EXPECT_MATRIX_NEAR(RotateVector(a.conjugate(), v), testing::Vec3(c["A_inv_apply_v"][n]),
                       4 * scale);
  }
}

TEST(Conversions, AxisAngle) {
  const Eigen::Quaterniond q = QuaternionFromAxisAngle(Eigen::Vector3d(0, 0, 2), kPi / 2);
  EXPECT_MATRIX_NEAR(q.coeffs(), Eigen::Vector4d(0, 0, std::sqrt(0.5), std::sqrt(0.5)), 2e-16);
  // Right-handed, active: 90 degrees about z takes x to y.
  EXPECT_MATRIX_NEAR(RotateVector(q, Eigen::Vector3d::UnitX()), Eigen::Vector3d::UnitY(), 4e-16);
  EXPECT_THROW(QuaternionFromAxisAngle(Eigen::Vector3d::Zero(), 1.0), std::invalid_argument);
  const AxisAngle identity = AxisAngleFromQuaternion(Eigen::Quaterniond::Identity());
  EXPECT_EQ(identity.angle, 0.0);
  EXPECT_EQ(identity.axis, Eigen::Vector3d::UnitX());
  std::mt19937 rng(3);
  for (int n = 0; n < 500; ++n) {
    const Eigen::Quaterniond r = RandomQuaternion(rng);
    const AxisAngle aa = AxisAngleFromQuaternion(r);
    EXPECT_GE(aa.angle, 0.0);
    EXPECT_LE(aa.angle, kPi);
    EXPECT_NEAR(aa.axis.norm(), 1.0, 4e-16);
    EXPECT_LT(QuatDistance(QuaternionFromAxisAngle(aa.axis, aa.angle), r), 1e-15);
    EXPECT_LT(QuatDistance(QuaternionFromAxisAngle(aa.axis, aa.angle),
                           Eigen::Quaterniond(Eigen::AngleAxisd(aa.angle, aa.axis))),
              1e-15);
  }
}

TEST(Conversions, MatrixRoundTripsEveryBranch) {
  std::mt19937 rng(11);
  // Random rotations, the identity, and rotations by pi and near pi about each axis (each of
  // Shepperd's four branches, including those where the trace is -1).
  std::vector<Eigen::Quaterniond> cases = {Eigen::Quaterniond::Identity()};
  for (int axis = 0; axis < 3; ++axis) {
    for (const double angle : {kPi, kPi - 1e-8, -kPi + 1e-8, 1e-8, 2.0}) {
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u[axis] = 1.0;
      u += Eigen::Vector3d(0.01, -0.02, 0.03);
      cases.push_back(QuaternionFromAxisAngle(u, angle));
    }
  }
  for (int n = 0; n < 1000; ++n) cases.push_back(RandomQuaternion(rng));
  for (const Eigen::Quaterniond& q : cases) {
    const Eigen::Matrix3d R = RotationMatrixFromQuaternion(q);
    EXPECT_MATRIX_NEAR(R, q.toRotationMatrix(), 1e-15);  // Eigen's own formula
    EXPECT_MATRIX_NEAR(R * R.transpose(), Eigen::Matrix3d::Identity(), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 4e-15);  // six triple products
    const Eigen::Quaterniond back = QuaternionFromRotationMatrix(R);
    EXPECT_GE(back.w(), 0.0);
    EXPECT_NEAR(back.norm(), 1.0, 4e-16);
    EXPECT_LT(QuatDistance(back, q), 1e-15) << q.coeffs().transpose();
    // The sandwich with a non-unit quaternion is the same rotation.
    const Eigen::Vector3d v(0.3, -1.2, 2.0);
    const Eigen::Quaterniond scaled(3.0 * q.w(), 3.0 * q.x(), 3.0 * q.y(), 3.0 * q.z());
    EXPECT_MATRIX_NEAR(RotateVector(scaled, v), R * v, 4e-15);
    EXPECT_MATRIX_NEAR(RotateVector(q, v), q * v, 4e-15);
  }
}

TEST(Conversions, LogExpIdentityNearIdentityNearPiRandom) {
  EXPECT_EQ(QuaternionLog(Eigen::Quaterniond::Identity()), Eigen::Vector3d::Zero());
  EXPECT_EQ(QuaternionExp(Eigen::Vector3d::Zero()).coeffs(),
            Eigen::Quaterniond::Identity().coeffs());
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int n = 0; n < 1000; ++n) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    for (const double angle :
         {1e-300, 1e-12, 1e-8, 1e-5, 1e-4, 0.3, 3.0, kPi - 1e-8, kPi - 1e-12}) {
      const Eigen::Vector3d r = angle * u;
      const Eigen::Quaterniond q = QuaternionExp(r);
      EXPECT_NEAR(q.norm(), 1.0, 4e-16);
      // Relative error of log(exp(r)): the angle from atan2 is exact to a few ulp at any angle.
      EXPECT_LE((QuaternionLog(q) - r).norm(), 1e-15 * angle) << angle;
      EXPECT_LE((QuaternionLog(Negated(q)) - r).norm(), 1e-15 * angle) << angle;
      EXPECT_LT(QuatDistance(q, Eigen::Quaterniond(Eigen::AngleAxisd(angle, u))), 1e-15);
    }
    // Beyond pi the log returns the equivalent rotation with angle 2 pi - theta about -u.
    const Eigen::Vector3d beyond = (kPi + 0.25) * u;
    EXPECT_MATRIX_NEAR(QuaternionLog(QuaternionExp(beyond)), -(kPi - 0.25) * u, 4e-15);
  }
  // At exactly pi the axis is kept.
  const Eigen::Quaterniond half_turn(0.0, 0.0, 1.0, 0.0);
  EXPECT_MATRIX_NEAR(QuaternionLog(half_turn), Eigen::Vector3d(0, kPi, 0), 0.0);
}

TEST(Conversions, AngularDistance) {
  const Eigen::Quaterniond a = QuaternionExp(Eigen::Vector3d(0.1, 0.2, -0.3));
  const Eigen::Quaterniond step = QuaternionExp(Eigen::Vector3d(0, 0, 1e-9));
  // a * step is rounded to ~1e-16 per component, so the angle is known to ~4e-16 absolute.
  EXPECT_NEAR(AngularDistance(a, a * step), 1e-9, 5e-16);
  EXPECT_NEAR(AngularDistance(Eigen::Quaterniond::Identity(), step), 1e-9, 1e-24);
  EXPECT_NEAR(AngularDistance(a, Negated(a)), 0.0, 0.0);
  const Eigen::Quaterniond turn = QuaternionExp(Eigen::Vector3d(0, kPi - 1e-9, 0));
  EXPECT_NEAR(AngularDistance(a, a * turn), kPi - 1e-9, 1e-15);
}

TEST(Conversions, HemisphereContinuity) {
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 0.1);
  std::bernoulli_distribution flip(0.5);
  std::vector<Eigen::Quaterniond> truth = {RandomQuaternion(rng)}, seq;
  for (int t = 1; t < 500; ++t)
    truth.push_back(truth.back() * QuaternionExp({g(rng), g(rng), g(rng)}));
  for (const auto& q : truth) seq.push_back(flip(rng) ? Negated(q) : q);
  const Eigen::Quaterniond first = seq.front();
  MakeHemisphereContinuous(&seq);
  EXPECT_EQ(seq.front().coeffs(), first.coeffs());
  for (size_t t = 0; t < seq.size(); ++t) {
    EXPECT_EQ(QuatDistance(seq[t], truth[t]), 0.0);  // the same rotation, exactly +-
    if (t > 0) {
      EXPECT_GE(seq[t].coeffs().dot(seq[t - 1].coeffs()), 0.0);
    }
  }
  EXPECT_EQ(InHemisphereOf(Negated(first), first).coeffs(), first.coeffs());
}

}  // namespace
}  // namespace hamilton
