#include "synthetic/random.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

TEST(SyntheticRandom, StreamsAreDeterministicAndIndependent) {
  Rng a = Rng::Stream(1, "rig"), b = Rng::Stream(1, "rig"), c = Rng::Stream(1, "board"),
      d = Rng::Stream(2, "rig");
  const double x = a.Uniform();
  EXPECT_EQ(x, b.Uniform());
  EXPECT_NE(x, c.Uniform());
  EXPECT_NE(x, d.Uniform());
  // The engine is std::mt19937_64, whose 10000th output the standard fixes.
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(SyntheticRandom, DistributionsHaveTheirMoments) {
  Rng rng(42);
  const int n = 200000;
  double sum = 0, sum2 = 0, usum = 0;
  int poisson = 0, heads = 0;
  for (int i = 0; i < n; ++i) {
    const double g = rng.Gaussian(2.0);
    sum += g;
    sum2 += g * g;
    const double u = rng.Uniform(-1.0, 3.0);
    ASSERT_GE(u, -1.0);
    ASSERT_LT(u, 3.0);
    usum += u;
    poisson += rng.Poisson(1.5);
    heads += rng.Bernoulli(0.3) ? 1 : 0;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum2 / n), 2.0, 0.02);
  EXPECT_NEAR(usum / n, 1.0, 0.01);
  EXPECT_NEAR(static_cast<double>(poisson) / n, 1.5, 0.01);
  EXPECT_NEAR(static_cast<double>(heads) / n, 0.3, 0.005);
  for (int i = 0; i < 1000; ++i) EXPECT_NEAR(rng.UnitVector().norm(), 1.0, 1e-12);
}

TEST(SyntheticRandom, ShuffleIsAPermutation) {
  Rng rng(3);
  std::vector<int> v(50);
  for (int i = 0; i < 50; ++i) v[i] = i;
  rng.Shuffle(&v);
  std::vector<int> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < 50; ++i) EXPECT_EQ(sorted[i], i);
  int moved = 0;
  for (int i = 0; i < 50; ++i) moved += v[i] != i ? 1 : 0;
  EXPECT_GT(moved, 30);
}

}  // namespace
}  // namespace hamilton
