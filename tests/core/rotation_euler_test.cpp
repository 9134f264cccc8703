// Euler angles: all 24 sequences against scipy 1.10.1, round trips, gimbal lock and the unwrap.

#include "core/rotation/euler.h"

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/core/rotation_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::QuatDistance;
using testing::RandomQuaternion;
constexpr double kPi = std::numbers::pi;

std::vector<EulerSequence> AllSequences() {
  std::vector<EulerSequence> out;
  for (const bool intrinsic : {true, false})
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c)
          if (a != b && b != c) out.push_back(EulerSequence{{a, b, c}, intrinsic});
  return out;
}

// Angle error of Euler angles from a double-precision quaternion, near a well-conditioned case:
// the outer angles are divided by the distance to gimbal lock (cos of the middle angle for
// Tait-Bryan, sin for proper Euler), so the tolerance grows as 1/that.
double EulerTolerance(const Eigen::Vector3d& angles, const EulerSequence& seq) {
  const double c =
      IsProperEuler(seq) ? std::abs(std::sin(angles[1])) : std::abs(std::cos(angles[1]));
  return 1e-14 + 1e-14 / c;
}

TEST(EulerSequence, ParseAndPrintAll24) {
  const auto all = AllSequences();
  ASSERT_EQ(all.size(), 24u);
  for (const EulerSequence& seq : all) {
    const EulerSequence parsed = EulerSequence::Parse(seq.ToString());
    EXPECT_EQ(parsed.axes, seq.axes);
    EXPECT_EQ(parsed.intrinsic, seq.intrinsic);
  }
  EXPECT_EQ(EulerSequence::Parse("ZYX").ToString(), "ZYX");
  EXPECT_TRUE(EulerSequence::Parse("ZYX").intrinsic);
  EXPECT_FALSE(EulerSequence::Parse("zyx").intrinsic);
  EXPECT_EQ(EulerSequence::Parse("zxz").axes, (std::array<int, 3>{2, 0, 2}));
}

TEST(EulerSequence, RejectsBadStrings) {
  for (const char* bad : {"", "XY", "XYZX", "XXY", "XYY", "XyZ", "abc", "XWZ", "x y"}) {
    EXPECT_THROW(EulerSequence::Parse(bad), std::invalid_argument) << bad;
  }
}

TEST(Euler, IntrinsicAndExtrinsicDefinitions) {
  const double a = 0.3, b = -0.7, c = 1.1;
  const auto rx = [](double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX()); };
  const auto ry = [](double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitY()); };
  const auto rz = [](double t) { return Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ()); };
  const Eigen::Quaterniond zyx_intrinsic(rz(a) * ry(b) *
                                         rx(c));  // BVH "Zrotation Yrotation Xrotation"
  const Eigen::Quaterniond zyx_extrinsic(rx(c) * ry(b) * rz(a));
  EXPECT_LT(
      QuatDistance(QuaternionFromEuler({a, b, c}, EulerSequence::Parse("ZYX")), zyx_intrinsic),
      1e-15);
  EXPECT_LT(
      QuatDistance(QuaternionFromEuler({a, b, c}, EulerSequence::Parse("zyx")), zyx_extrinsic),
      1e-15);
}

TEST(Euler, MatchesScipyRandomRotationsAllSequences) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_rotation_vectors.json");
  const nlohmann::json data = testing::LoadJson(path);
  int checked = 0;
  for (const auto& rotation : data["random_rotations"]) {
    const Eigen::Quaterniond q = testing::QuatFromXyzw(rotation["quat_xyzw"]);
    for (const auto& [name, value] : rotation["euler"].items()) {
      const EulerSequence seq = EulerSequence::Parse(name);
      const Eigen::Vector3d expected = testing::Vec3(value);
      // Angles -> quaternion: exact to rounding (three products, both sides rounded: ~10 ulp).
      EXPECT_LT(QuatDistance(QuaternionFromEuler(expected, seq), q), 2e-15) << name;
      // Quaternion -> angles, same branch as scipy.
      const Eigen::Vector3d angles = EulerFromQuaternion(q, seq);
      EXPECT_MATRIX_NEAR(angles, expected, EulerTolerance(expected, seq)) << name;
      // And the same from -q.
      const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
      EXPECT_MATRIX_NEAR(EulerFromQuaternion(minus_q, seq), expected,
                         EulerTolerance(expected, seq));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 40 * 24);
}

// scipy also takes one- and two-axis sequences ("z", "zx"); they are three-axis sequences with
// zero trailing angles, padded with an axis different from the last one.
void PadSequence(std::string* name, std::vector<double>* angles) {
  const bool upper = std::isupper(static_cast<unsigned char>((*name)[0])) != 0;
  while (name->size() < 3) {
    const int last = std::tolower(static_cast<unsigned char>(name->back())) - 'x';
    name->push_back(static_cast<char>((upper ? 'X' : 'x') + (last + 1) % 3));
    angles->push_back(0.0);
  }
}

TEST(Euler, MatchesScipyLiterals) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_test_rotation_literals.json");
  const nlohmann::json data = testing::LoadJson(path);
  int checked = 0;
  for (const char* group : {"euler_to_matrix", "euler_to_quat"}) {
    for (const auto& item : data[group]) {
      std::string name = item["seq"];
      std::vector<double> degrees = item["angles_deg"].get<std::vector<double>>();
      PadSequence(&name, &degrees);
      const Eigen::Vector3d angles =
          Eigen::Vector3d(degrees[0], degrees[1], degrees[2]) * (kPi / 180.0);
      const Eigen::Quaterniond q = QuaternionFromEuler(angles, EulerSequence::Parse(name));
      if (item.contains("matrix")) {
        // The literals have 7 decimals, some rounded in the last one; scipy checks them at
        // decimal = 6.
        EXPECT_MATRIX_NEAR(q.toRotationMatrix(), testing::Mat3(item["matrix"]), 1.5e-6) << name;
      } else {
        EXPECT_LT(QuatDistance(q, testing::QuatFromXyzw(item["quat"])), 2e-16) << name;
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 8);
}

TEST(Euler, GimbalLockScipyMatricesThirdAngleZero) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_rotation_vectors.json");
  const nlohmann::json data = testing::LoadJson(path);
  for (const auto& item : data["gimbal_lock_angles_to_matrix"]) {
    const EulerSequence seq = EulerSequence::Parse(item["seq"].get<std::string>());
    const Eigen::Vector3d angles = testing::Vec3(item["angles_deg"]) * (kPi / 180.0);
    const Eigen::Matrix3d expected = testing::Mat3(item["matrix"]);
    const Eigen::Quaterniond q = QuaternionFromEuler(angles, seq);
    EXPECT_MATRIX_NEAR(q.toRotationMatrix(), expected, 1e-15);
    const Eigen::Vector3d back = EulerFromQuaternion(Eigen::Quaterniond(expected), seq);
    EXPECT_EQ(back[2], 0.0);
    EXPECT_NEAR(std::abs(back[1]), std::abs(angles[1]), 1e-15);
    EXPECT_LT(QuatDistance(QuaternionFromEuler(back, seq), q), 1e-15);
  }
}

TEST(Euler, RoundTripRandomAllSequences) {
  std::mt19937 rng(20261212);
  for (const EulerSequence& seq : AllSequences()) {
    for (int n = 0; n < 200; ++n) {
      const Eigen::Quaterniond q = RandomQuaternion(rng);
      const Eigen::Vector3d angles = EulerFromQuaternion(q, seq);
      EXPECT_LT(QuatDistance(QuaternionFromEuler(angles, seq), q), 1e-15) << seq.ToString();
      for (int k = 0; k < 3; ++k) {
        EXPECT_GT(angles[k], -kPi);
        EXPECT_LE(angles[k], kPi);
      }
      if (IsProperEuler(seq)) {
        EXPECT_GE(angles[1], 0.0);
      } else {
        EXPECT_LE(std::abs(angles[1]), kPi / 2);
      }
    }
  }
}

TEST(Euler, RoundTripIdentityNearIdentityAndNearLock) {
  for (const EulerSequence& seq : AllSequences()) {
    const bool proper = IsProperEuler(seq);
    const double lock = proper ? 0.0 : kPi / 2;
    for (const Eigen::Vector3d& angles :
         {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1e-8, -2e-8, 3e-8),
          Eigen::Vector3d(0.4, lock + 1e-8, -0.9), Eigen::Vector3d(0.4, lock - 1e-6, -0.9),
          Eigen::Vector3d(-2.0, (proper ? kPi : -kPi / 2) + 1e-7, 2.5),
          Eigen::Vector3d(0.4, lock, -0.9), Eigen::Vector3d(0.4, proper ? kPi : -kPi / 2, -0.9)}) {
      const Eigen::Quaterniond q = QuaternionFromEuler(angles, seq);
      const Eigen::Vector3d back = EulerFromQuaternion(q, seq);
      // Exact lock: a rounding-sized error; within the lock tolerance: at most that tolerance.
      EXPECT_LT(QuatDistance(QuaternionFromEuler(back, seq), q), 1e-15)
          << seq.ToString() << " " << angles.transpose() << " -> " << back.transpose();
    }
  }
}

TEST(Euler, GimbalLockPutsEverythingInTheFirstAngle) {
  for (const EulerSequence& seq : AllSequences()) {
    const double lock = IsProperEuler(seq) ? 0.0 : kPi / 2;
    const Eigen::Quaterniond q = QuaternionFromEuler({0.3, lock, 0.5}, seq);
    const Eigen::Vector3d back = EulerFromQuaternion(q, seq);
    EXPECT_EQ(back[2], 0.0) << seq.ToString();
    EXPECT_NEAR(back[1], lock, 1e-15);
    EXPECT_LT(QuatDistance(QuaternionFromEuler(back, seq), q), 1e-15) << seq.ToString();
  }
}

TEST(Euler, NearReturnsShiftedTripletsUnchanged) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const EulerSequence& seq : AllSequences()) {
    for (int n = 0; n < 50; ++n) {
      Eigen::Vector3d angles(u(rng), u(rng), u(rng));
      angles[1] = IsProperEuler(seq) ? std::abs(angles[1]) : angles[1] / 2.0;
      // Any 2-pi shift of a triplet, and the alternative solution, is found again.
      const Eigen::Vector3d shifted = angles + 2.0 * kPi * Eigen::Vector3d(1, -2, 3);
      const Eigen::Quaterniond q = QuaternionFromEuler(angles, seq);
      EXPECT_MATRIX_NEAR(EulerFromQuaternionNear(q, seq, shifted), shifted, 1e-12);
      const Eigen::Vector3d alternative(
          angles[0] + kPi, (IsProperEuler(seq) ? -angles[1] : kPi - angles[1]), angles[2] + kPi);
      EXPECT_LT(QuatDistance(QuaternionFromEuler(alternative, seq), q), 1e-15);
      EXPECT_MATRIX_NEAR(EulerFromQuaternionNear(q, seq, alternative), alternative, 1e-12);
    }
  }
}

// A motion through gimbal lock: for BVH's ZYX, the body pitches about y from -170 to 170 degrees
// while it yaws and rolls slowly. The unwrapped angles move continuously (no 180 degree jumps) and
// every frame reproduces its rotation.
TEST(Euler, NearIsContinuousThroughGimbalLock) {
  for (const EulerSequence& seq : AllSequences()) {
    const int frames = 341;
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    double max_step = 0.0;
    for (int f = 0; f < frames; ++f) {
      const double t = f / double(frames - 1);
      const Eigen::Vector3d truth(0.2 + 0.3 * t, (-170.0 + 340.0 * t) * kPi / 180.0,
                                  -0.1 + 0.2 * t);
      const Eigen::Quaterniond q = QuaternionFromEuler(truth, seq);
      const Eigen::Vector3d angles =
          f == 0 ? EulerFromQuaternion(q, seq) : EulerFromQuaternionNear(q, seq, previous);
      EXPECT_LT(QuatDistance(QuaternionFromEuler(angles, seq), q), 1e-14) << seq.ToString();
      if (f > 0) max_step = std::max(max_step, (angles - previous).cwiseAbs().maxCoeff());
      previous = angles;
    }
    // The middle angle changes by 1 degree a frame; a flip of branch would jump by ~pi.
    EXPECT_LT(max_step, 0.1) << seq.ToString();
  }
}

TEST(Euler, NearAtExactLockSplitsTheChangeEvenly) {
  const EulerSequence seq = EulerSequence::Parse("ZYX");
  const Eigen::Quaterniond q = QuaternionFromEuler({0.5, kPi / 2, 0.1}, seq);
  // At +90 degrees pitch only a0 - a2 is determined (here 0.4).
  const Eigen::Vector3d near = EulerFromQuaternionNear(q, seq, Eigen::Vector3d(0.3, 1.5, 0.3));
  EXPECT_NEAR(near[0] - near[2], 0.4, 1e-15);
  EXPECT_NEAR(near[0] + near[2], 0.6, 1e-15);
  EXPECT_LT(QuatDistance(QuaternionFromEuler(near, seq), q), 1e-15);
}

// Inside the lock tolerance the third angle is dropped; the rotation then moves by at most about
// kEulerGimbalLockTolerance (the dropped part is sin of the distance to the lock).
TEST(Euler, LockToleranceBoundsTheRotationError) {
  for (const EulerSequence& seq : AllSequences()) {
    const double lock = IsProperEuler(seq) ? 0.0 : kPi / 2;
    const double offset =
        IsProperEuler(seq) ? 0.5 * kEulerGimbalLockTolerance : -0.5 * kEulerGimbalLockTolerance;
    const Eigen::Quaterniond q = QuaternionFromEuler({0.3, lock + offset, 1.2}, seq);
    const Eigen::Vector3d back = EulerFromQuaternion(q, seq);
    EXPECT_EQ(back[2], 0.0) << seq.ToString();
    EXPECT_LT(2.0 * QuatDistance(QuaternionFromEuler(back, seq), q), kEulerGimbalLockTolerance);
  }
}

// A random walk of small rotations (up to ~1 degree a frame) in every sequence: the unwrapped
// angles reproduce each frame, and away from gimbal lock they change by little more than the
// rotation does (the outer angles by at most step / cos(middle), resp. / sin(middle)).
TEST(Euler, NearFollowsRandomWalks) {
  std::mt19937 rng(99);
  std::normal_distribution<double> g(0.0, 0.01);
  for (const EulerSequence& seq : AllSequences()) {
    Eigen::Quaterniond q = RandomQuaternion(rng);
    Eigen::Vector3d previous = EulerFromQuaternion(q, seq);
    for (int f = 0; f < 2000; ++f) {
      const Eigen::Quaterniond step = QuaternionFromEuler({g(rng), g(rng), g(rng)}, seq);
      q = q * step;
      const Eigen::Vector3d angles = EulerFromQuaternionNear(q, seq, previous);
      EXPECT_LT(QuatDistance(QuaternionFromEuler(angles, seq), q), 1e-13) << seq.ToString();
      const double conditioning =
          IsProperEuler(seq) ? std::abs(std::sin(angles[1])) : std::abs(std::cos(angles[1]));
      const double step_angle = 2.0 * std::asin(std::min(1.0, step.vec().norm()));
      if (conditioning > 0.2) {
        EXPECT_LT((angles - previous).cwiseAbs().maxCoeff(), 3.0 * step_angle / conditioning)
            << seq.ToString() << " frame " << f;
      }
      previous = angles;
    }
  }
}

}  // namespace
}  // namespace hamilton
