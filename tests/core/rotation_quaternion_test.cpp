// The general quaternion algebra: Hamilton's product rules, a product worked by hand, and the laws
// (associative, distributive, not commutative, multiplicative norm, inverse).

#include "core/rotation/quaternion.h"

#include <random>
#include <stdexcept>

#include "tests/testing.h"

namespace hamilton {
namespace {

Quaternion RandomQuaternionAnyNorm(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  return {u(rng), u(rng), u(rng), u(rng)};
}

double MaxAbsDiff(const Quaternion& a, const Quaternion& b) {
  return std::max(
      {std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

TEST(Quaternion, HamiltonsRules) {
  const Quaternion one(1, 0, 0, 0), i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  EXPECT_EQ(i * i, -one);
  EXPECT_EQ(j * j, -one);
  EXPECT_EQ(k * k, -one);
  EXPECT_EQ(i * j * k, -one);
  EXPECT_EQ(i * j, k);
  EXPECT_EQ(j * i, -k);
  EXPECT_EQ(j * k, i);
  EXPECT_EQ(k * j, -i);
  EXPECT_EQ(k * i, j);
  EXPECT_EQ(i * k, -j);
}

// (2 - i + j + 3k)(-1 + i + 4j - 2k), term by term with ij = k, jk = i, ki = j and their reverses
// negative:
//    2 (-1 + i + 4j - 2k)  = -2 + 2i + 8j - 4k
//   -i (-1 + i + 4j - 2k)  =  i + 1 - 4k + 2ik = 1 + i - 2j - 4k           (ik = -j)
//    j (-1 + i + 4j - 2k)  = -j + ji - 4 - 2jk = -4 - 2i - j - k           (ji = -k, jk = i)
//   3k (-1 + i + 4j - 2k)  = -3k + 3j + 12kj + 6 = 6 - 12i + 3j - 3k       (ki = j, kj = -i)
//   sum: real -2 + 1 - 4 + 6 = 1; i 2 + 1 - 2 - 12 = -11; j 8 - 2 - 1 + 3 = 8; k -4 - 4 - 1 - 3 =
//   -12
// so the product is 1 - 11i + 8j - 12k. Check: |a|^2 |b|^2 = 15 * 22 = 330 = 1 + 121 + 64 + 144.
// The other order differs by 2 (a_vec x b_vec) = 2 (-14, 1, -5): ba = 1 + 17i + 6j - 2k.
TEST(Quaternion, ProductByHand) {
  const Quaternion a(2, -1, 1, 3), b(-1, 1, 4, -2);
  EXPECT_EQ(a * b, Quaternion(1, -11, 8, -12));
  EXPECT_EQ(b * a, Quaternion(1, 17, 6, -2));
  EXPECT_EQ(SquaredNorm(a * b), 330.0);
  EXPECT_EQ(SquaredNorm(a), 15.0);
  EXPECT_EQ(SquaredNorm(b), 22.0);
  // Eigen uses the same product.
  const Eigen::Quaterniond e = a.ToEigen() * b.ToEigen();
  EXPECT_EQ(Quaternion::FromEigen(e), Quaternion(1, -11, 8, -12));
}

TEST(Quaternion, SumConjugateInverseByHand) {
  const Quaternion a(2, -1, 1, 3), b(-1, 1, 4, -2);
  EXPECT_EQ(a + b, Quaternion(1, 0, 5, 1));
  EXPECT_EQ(a - b, Quaternion(3, -2, -3, 5));
  EXPECT_EQ(Conjugate(a), Quaternion(2, 1, -1, -3));
  EXPECT_EQ(a * Conjugate(a), Quaternion(15, 0, 0, 0));
  const Quaternion inv = Inverse(a);  // (2 + i - j - 3k) / 15
  EXPECT_LT(MaxAbsDiff(inv, Quaternion(2.0 / 15, 1.0 / 15, -1.0 / 15, -3.0 / 15)), 1e-16);
  EXPECT_LT(MaxAbsDiff(a * inv, Quaternion(1, 0, 0, 0)), 4e-16);
  EXPECT_LT(MaxAbsDiff(inv * a, Quaternion(1, 0, 0, 0)), 4e-16);
  EXPECT_DOUBLE_EQ(Norm(Quaternion(1, 2, 2, 4)), 5.0);
  EXPECT_THROW(Inverse(Quaternion()), std::domain_error);
}

// The laws on random quaternions of norm up to 6. Each component of a triple product is a sum of
// 16 terms of size up to |a||b||c| ~ 200, so rounding differences stay below ~1e-12.
TEST(Quaternion, AlgebraLawsRandom) {
  std::mt19937 rng(42);
  int non_commuting = 0;
  for (int n = 0; n < 1000; ++n) {
    const Quaternion a = RandomQuaternionAnyNorm(rng), b = RandomQuaternionAnyNorm(rng),
                     c = RandomQuaternionAnyNorm(rng);
    const double scale = Norm(a) * Norm(b) * Norm(c);
    EXPECT_LE(MaxAbsDiff((a * b) * c, a * (b * c)), 1e-15 * 16 * scale);
    EXPECT_LE(MaxAbsDiff(a * (b + c), a * b + a * c), 1e-15 * 8 * Norm(a) * (Norm(b) + Norm(c)));
    EXPECT_LE(MaxAbsDiff((a + b) * c, a * c + b * c), 1e-15 * 8 * Norm(c) * (Norm(a) + Norm(b)));
    EXPECT_NEAR(Norm(a * b), Norm(a) * Norm(b), 1e-15 * 8 * Norm(a) * Norm(b));
    EXPECT_LE(MaxAbsDiff(Conjugate(a * b), Conjugate(b) * Conjugate(a)),
              1e-15 * 8 * Norm(a) * Norm(b));
    EXPECT_LE(MaxAbsDiff(Inverse(a * b), Inverse(b) * Inverse(a)),
              1e-15 * 16 / (Norm(a) * Norm(b)));
    EXPECT_LE(MaxAbsDiff(a * Inverse(a), Quaternion(1, 0, 0, 0)), 1e-15 * 8);
    // ab - ba = 2 (a_vec x b_vec): zero only when the vector parts are parallel.
    const Quaternion commutator = a * b - b * a;
    const Eigen::Vector3d cross = 2.0 * a.Vec().cross(b.Vec());
    EXPECT_LE(MaxAbsDiff(commutator, Quaternion::Pure(cross)), 1e-15 * 8 * Norm(a) * Norm(b));
    if (cross.norm() > 1e-3) ++non_commuting;
  }
  EXPECT_EQ(non_commuting, 1000);
}

TEST(Quaternion, WxyzOrderForFiles) {
  const Eigen::Quaterniond q(0.5, -0.5, 0.5, -0.5);  // Eigen's constructor is (w, x, y, z)
  EXPECT_EQ(ToWxyz(q), Eigen::Vector4d(0.5, -0.5, 0.5, -0.5));
  EXPECT_EQ(q.coeffs(), Eigen::Vector4d(-0.5, 0.5, -0.5, 0.5));  // but coeffs() is (x, y, z, w)
  EXPECT_EQ(FromWxyz(ToWxyz(q)).coeffs(), q.coeffs());
}

}  // namespace
}  // namespace hamilton
