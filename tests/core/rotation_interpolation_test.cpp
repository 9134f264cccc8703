// Slerp, piecewise slerp (against scipy's Slerp) and the squad spline: endpoints, constant angular
// speed, stability at 0 and pi, passing through keys, C1 continuity, Shoemake's uniform formula.

#include "core/rotation/interpolation.h"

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

Eigen::Quaterniond Negated(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
}

TEST(Slerp, EndpointsShorterArcAndConstantSpeed) {
  std::mt19937 rng(1);
  for (int n = 0; n < 300; ++n) {
    const Eigen::Quaterniond q0 = RandomQuaternion(rng), q1 = RandomQuaternion(rng);
    EXPECT_LT(QuatDistance(Slerp(q0, q1, 0.0), q0), 4e-16);  // renormalised: rounding only
    EXPECT_LT(QuatDistance(Slerp(q0, q1, 1.0), q1), 1e-15);
    // The arc is the shorter one whatever the sign of q1, and has the angle between them.
    const double angle = AngularDistance(q0, q1);
    for (const Eigen::Quaterniond& end : {q1, Negated(q1)}) {
      for (int k = 0; k < 10; ++k) {
        const double t0 = k / 10.0, t1 = (k + 1) / 10.0;
        const Eigen::Quaterniond a = Slerp(q0, end, t0), b = Slerp(q0, end, t1);
        EXPECT_NEAR(a.norm(), 1.0, 4e-16);
        EXPECT_NEAR(AngularDistance(a, b), angle / 10.0, 1e-14);  // constant angular speed
        EXPECT_NEAR(AngularDistance(q0, a), angle * t0, 1e-14);
      }
    }
    // Slerp agrees with Eigen's (which also takes the shorter arc).
    EXPECT_LT(QuatDistance(Slerp(q0, q1, 0.3), q0.slerp(0.3, q1)), 1e-14);
  }
}

TEST(Slerp, StableNearZeroAndNearPi) {
  const Eigen::Quaterniond q0 = QuaternionExp(Eigen::Vector3d(0.4, -0.2, 0.1));
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  // theta -> 0: exact to rounding (a direct sin(t theta)/sin(theta) would divide 0 by 0).
  for (const double theta : {0.0, 1e-300, 1e-15, 1e-10, 1e-6}) {
    const Eigen::Quaterniond q1 = q0 * QuaternionExp(theta * axis);
    const Eigen::Quaterniond mid = Slerp(q0, q1, 0.5);
    EXPECT_TRUE(mid.coeffs().allFinite());
    EXPECT_LT(QuatDistance(mid, q0 * QuaternionExp(0.5 * theta * axis)), 4e-16) << theta;
  }
  // theta -> pi: the midpoint is a quarter turn from both ends.
  for (const double theta : {kPi - 1e-6, kPi - 1e-10, kPi - 1e-14, kPi}) {
    const Eigen::Quaterniond q1 = q0 * QuaternionExp(theta * axis);
    const Eigen::Quaterniond mid = Slerp(q0, q1, 0.5);
    EXPECT_NEAR(AngularDistance(q0, mid), 0.5 * theta, 1e-14) << theta;
    EXPECT_NEAR(AngularDistance(mid, q1), 0.5 * theta, 1e-14) << theta;
  }
}

TEST(SlerpKeys, MatchesScipy) {
  HAMILTON_REQUIRE_SHARED(path, "vectors/scipy_rotation_vectors.json");
  const nlohmann::json data = testing::LoadJson(path);
  const auto& s = data["slerp"];
  std::vector<double> times;
  std::vector<Eigen::Quaterniond> keys;
  for (const auto& t : s["key_times"]) times.push_back(t.get<double>());
  for (const auto& q : s["key_xyzw"]) keys.push_back(testing::QuatFromXyzw(q));
  for (size_t n = 0; n < s["times"].size(); ++n) {
    const Eigen::Quaterniond got = SlerpKeys(times, keys, s["times"][n].get<double>());
    EXPECT_LT(QuatDistance(got, testing::QuatFromXyzw(s["result_xyzw"][n])), 1e-15);
  }
  EXPECT_THROW(SlerpKeys(times, keys, times.back() + 1.0), std::out_of_range);
  EXPECT_THROW(SlerpKeys({0.0, 0.0}, {keys[0], keys[1]}, 0.0), std::invalid_argument);
  EXPECT_THROW(SlerpKeys({0.0}, {keys[0]}, 0.0), std::invalid_argument);
  EXPECT_THROW(SlerpKeys({0.0, 1.0}, {keys[0]}, 0.0), std::invalid_argument);
}

// Random keys 10 to 40 degrees apart, with random signs, at non-uniform times.
void RandomKeys(std::mt19937& rng, int n, bool uniform, std::vector<double>* times,
                std::vector<Eigen::Quaterniond>* keys) {
  std::uniform_real_distribution<double> dt(0.5, 2.0), angle(0.17, 0.7);
  std::normal_distribution<double> g;
  std::bernoulli_distribution flip(0.5);
  Eigen::Quaterniond q = RandomQuaternion(rng);
  double t = 0.3;
  for (int i = 0; i < n; ++i) {
    times->push_back(t);
    keys->push_back(flip(rng) ? Negated(q) : q);
    t += uniform ? 1.0 : dt(rng);
    q = q * QuaternionExp(angle(rng) * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized());
  }
}

TEST(SquadSpline, PassesThroughKeys) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> times;
    std::vector<Eigen::Quaterniond> keys;
    RandomKeys(rng, 8, trial % 2 == 0, &times, &keys);
    const SquadSpline spline(times, keys);
    for (size_t i = 0; i < keys.size(); ++i) {
      EXPECT_LT(QuatDistance(spline.Evaluate(times[i]), keys[i]), 1e-15);
    }
    EXPECT_THROW(spline.Evaluate(times.front() - 1e-9), std::out_of_range);
  }
}

// The body angular velocity at key i, from the left and from the right: second-order one-sided
// differences of f(t) = log(q_i^-1 S(t)), f(t_i) = 0. With step d = 1e-5 the truncation error is
// ~|S'''| d^2 ~ 1e-10 and the rounding error ~1e-16 / d ~ 1e-11.
Eigen::Vector3d OneSidedVelocity(const SquadSpline& s, const Eigen::Quaterniond& key, double t,
                                 double d) {
  const Eigen::Vector3d f1 = QuaternionLog(key.conjugate() * s.Evaluate(t + d));
  const Eigen::Vector3d f2 = QuaternionLog(key.conjugate() * s.Evaluate(t + 2 * d));
  return (4.0 * f1 - f2) / (2.0 * d);
}

TEST(SquadSpline, IsC1AtKeysUniformAndNonUniform) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> times;
    std::vector<Eigen::Quaterniond> keys;
    RandomKeys(rng, 6, trial % 2 == 0, &times, &keys);
    const SquadSpline spline(times, keys);
    for (size_t i = 1; i + 1 < keys.size(); ++i) {
      const Eigen::Quaterniond key = spline.keys()[i];
      const Eigen::Vector3d right = OneSidedVelocity(spline, key, times[i], 1e-5);
      const Eigen::Vector3d left = OneSidedVelocity(spline, key, times[i], -1e-5);
      EXPECT_MATRIX_NEAR(right, spline.KeyAngularVelocity(static_cast<int>(i)), 1e-8);
      EXPECT_MATRIX_NEAR(left, spline.KeyAngularVelocity(static_cast<int>(i)), 1e-8);
    }
  }
}

// Piecewise slerp has a kink at every key: the same check sees it (so the C1 test has teeth).
TEST(SquadSpline, PiecewiseSlerpIsNotC1) {
  std::mt19937 rng(4);
  std::vector<double> times;
  std::vector<Eigen::Quaterniond> keys;
  RandomKeys(rng, 3, true, &times, &keys);
  MakeHemisphereContinuous(&keys);
  const double d = 1e-5;
  const auto velocity = [&](double sign) -> Eigen::Vector3d {
    return QuaternionLog(keys[1].conjugate() * SlerpKeys(times, keys, times[1] + sign * d)) /
           (sign * d);
  };
  EXPECT_GT((velocity(1) - velocity(-1)).norm(), 0.05);
}

TEST(SquadSpline, UniformTimesAreShoemakesSquad) {
  std::mt19937 rng(5);
  std::vector<double> times;
  std::vector<Eigen::Quaterniond> keys;
  RandomKeys(rng, 5, true, &times, &keys);
  const SquadSpline spline(times, keys);
  std::vector<Eigen::Quaterniond> q = spline.keys();
  // Shoemake 1987: s_i = q_i exp(-(log(q_i^-1 q_i+1) + log(q_i^-1 q_i-1)) / 4), end keys s = q.
  std::vector<Eigen::Quaterniond> s = q;
  for (size_t i = 1; i + 1 < q.size(); ++i) {
    s[i] = q[i] * QuaternionExp(-0.25 * (QuaternionLog(q[i].conjugate() * q[i + 1]) +
                                         QuaternionLog(q[i].conjugate() * q[i - 1])));
  }
  // The end keys of our spline use one-sided velocities, which also give a = q there.
  for (size_t i = 0; i + 1 < q.size(); ++i) {
    for (const double u : {0.1, 0.25, 0.5, 0.8}) {
      const Eigen::Quaterniond expected =
          Slerp(Slerp(q[i], q[i + 1], u), Slerp(s[i], s[i + 1], u), 2 * u * (1 - u));
      EXPECT_LT(QuatDistance(spline.Evaluate(times[i] + u), expected), 1e-15);
    }
  }
}

TEST(SquadSpline, UniformRotationAboutAnAxisIsExact) {
  const Eigen::Vector3d axis = Eigen::Vector3d(-1, 0.5, 2).normalized();
  const double rate = 0.8;  // rad per unit time
  const Eigen::Quaterniond start = QuaternionExp(Eigen::Vector3d(0.3, 0.2, 0.1));
  std::vector<double> times;
  std::vector<Eigen::Quaterniond> keys;
  for (int i = 0; i < 6; ++i) {
    times.push_back(0.5 * i);
    keys.push_back(start * QuaternionExp(rate * 0.5 * i * axis));
  }
  const SquadSpline spline(times, keys);
  for (double t = 0.0; t <= 2.5; t += 0.0625) {
    EXPECT_LT(QuatDistance(spline.Evaluate(t), start * QuaternionExp(rate * t * axis)), 2e-15) << t;
  }
}

}  // namespace
}  // namespace hamilton
