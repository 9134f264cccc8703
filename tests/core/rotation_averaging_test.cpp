// Markley's weighted rotation average: exact on symmetric sets, sign-blind, recovers the mean of
// noisy copies, weights act as multiplicities.

#include "core/rotation/averaging.h"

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

Eigen::Quaterniond Negated(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
}

TEST(AverageRotations, SingleRotationAndTwoAboutOneAxis) {
  std::mt19937 rng(1);
  const Eigen::Quaterniond q = RandomQuaternion(rng);
  const RotationAverage single = AverageRotations({Negated(q)});
  EXPECT_LT(QuatDistance(single.mean, q), 1e-15);
  EXPECT_NEAR(single.largest_eigenvalue, 1.0, 1e-15);
  EXPECT_NEAR(single.eigenvalue_gap, 1.0, 1e-15);
  // Equal weights, the same axis: the midpoint.
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  const RotationAverage two = AverageRotations({q, q * QuaternionExp(1.2 * axis)});
  EXPECT_LT(QuatDistance(two.mean, q * QuaternionExp(0.6 * axis)), 1e-15);
}

// Pairs q exp(+d), q exp(-d) are symmetric about q, so M's top eigenvector is q exactly.
TEST(AverageRotations, SymmetricPairsGiveTheCentreExactly) {
  std::mt19937 rng(2);
  std::normal_distribution<double> g(0.0, 0.3);
  std::bernoulli_distribution flip(0.5);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond centre = RandomQuaternion(rng);
    std::vector<Eigen::Quaterniond> set;
    std::vector<double> weights;
    for (int k = 0; k < 10; ++k) {
      const Eigen::Vector3d d(g(rng), g(rng), g(rng));
      const double w = 0.5 + k;
      for (const Eigen::Quaterniond& member :
           {centre * QuaternionExp(d), centre * QuaternionExp(-d)}) {
        set.push_back(flip(rng) ? Negated(member) : member);  // signs do not matter
        weights.push_back(w);
      }
    }
    const RotationAverage avg = AverageRotations(set, weights);
    EXPECT_LT(QuatDistance(avg.mean, centre), 1e-14);
    EXPECT_NEAR(avg.mean.norm(), 1.0, 4e-16);
    EXPECT_GT(avg.eigenvalue_gap, 0.1);
  }
}

// Noisy copies with isotropic noise of sigma per axis: the average's error per axis has standard
// deviation about sigma / sqrt(N), so its angle stays below 5 sqrt(3) sigma / sqrt(N).
TEST(AverageRotations, RecoversTheMeanOfNoisyCopies) {
  std::mt19937 rng(3);
  const double sigma = 0.05;
  const int count = 2000;
  std::normal_distribution<double> g(0.0, sigma);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::Quaterniond truth = RandomQuaternion(rng);
    std::vector<Eigen::Quaterniond> noisy;
    for (int k = 0; k < count; ++k)
      noisy.push_back(truth * QuaternionExp({g(rng), g(rng), g(rng)}));
    const RotationAverage avg = AverageRotations(noisy);
    EXPECT_LT(AngularDistance(avg.mean, truth), 5.0 * std::sqrt(3.0) * sigma / std::sqrt(count));
  }
}

TEST(AverageRotations, WeightsAreMultiplicities) {
  std::mt19937 rng(4);
  const Eigen::Quaterniond a = RandomQuaternion(rng), b = RandomQuaternion(rng),
                           c = RandomQuaternion(rng);
  const RotationAverage weighted = AverageRotations({a, b, c}, {3.0, 1.0, 0.0});
  const RotationAverage repeated = AverageRotations({a, a, a, b});
  EXPECT_LT(QuatDistance(weighted.mean, repeated.mean), 1e-14);
  // The result is in the hemisphere of the heaviest input.
  EXPECT_GE(weighted.mean.coeffs().dot(a.coeffs()), 0.0);
  const RotationAverage flipped = AverageRotations({Negated(a), b, c}, {3.0, 1.0, 0.0});
  EXPECT_GE(flipped.mean.coeffs().dot(-a.coeffs()), 0.0);
}

TEST(AverageRotations, AmbiguousAndBadInput) {
  // Two half-turn-apart rotations with equal weights: every rotation between them is a mean.
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond half_turn(0.0, 1.0, 0.0, 0.0);
  EXPECT_NEAR(AverageRotations({q, half_turn}).eigenvalue_gap, 0.0, 1e-15);
  EXPECT_THROW(AverageRotations({}), std::invalid_argument);
  EXPECT_THROW(AverageRotations({q}, {1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(AverageRotations({q, q}, {1.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(AverageRotations({q, q}, {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(AverageRotations({q}, {std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
