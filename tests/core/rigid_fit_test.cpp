#include "core/rigid_fit.h"

#include <cmath>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "tests/solve/solve_testing.h"  // RandomRotation, AngleBetween: core types only
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(FitRigid, RecoversARandomTransformExactly) {
  std::mt19937 rng(21);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial) {
    const Rigid3d b_from_a(testing::RandomRotation(rng, M_PI),
                           Eigen::Vector3d(normal(rng), normal(rng), normal(rng)));
    std::vector<Eigen::Vector3d> a, b;
    for (int i = 0; i < 3 + trial % 4; ++i) {
      a.push_back(0.2 * Eigen::Vector3d(normal(rng), normal(rng), normal(rng)));
      b.push_back(b_from_a * a.back());
    }
    const std::optional<Rigid3d> fit = FitRigid(a, b);
    ASSERT_TRUE(fit.has_value());
    EXPECT_LT(testing::AngleBetween(fit->rotation, b_from_a.rotation), 1e-9);
    EXPECT_MATRIX_NEAR(fit->translation, b_from_a.translation, 1e-9);
  }
}

// Points spread over a 2 m cube, without and with the spread checks the labelling uses.
TEST(FitRigid, RecoversATransformOfWidelySpreadPoints) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Rigid3d truth(
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
      Eigen::Vector3d(0.3, -1.0, 2.0));
  std::vector<Eigen::Vector3d> a, b;
  for (int i = 0; i < 5; ++i) {
    a.emplace_back(u(rng), u(rng), u(rng));
    b.push_back(truth * a.back());
  }
  for (const RigidFitOptions& options :
       {RigidFitOptions{}, RigidFitOptions{.min_spread_ratio = 0.0},
        RigidFitOptions{.min_spread_m = 0.01, .min_spread_ratio = 0.0}}) {
    const std::optional<Rigid3d> fit = FitRigid(a, b, options);
    ASSERT_TRUE(fit.has_value());
    EXPECT_LT((fit->translation - truth.translation).norm(), 1e-12);
    EXPECT_LT(fit->rotation.angularDistance(truth.rotation), 1e-12);
  }
}

TEST(FitRigid, WeightsSelectThePointsThatCount) {
  std::mt19937 rng(22);
  const Rigid3d b_from_a(testing::RandomRotation(rng, M_PI), Eigen::Vector3d(1, 2, 3));
  std::vector<Eigen::Vector3d> a = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}};
  std::vector<Eigen::Vector3d> b;
  for (const auto& p : a) b.push_back(b_from_a * p);
  b[3] += Eigen::Vector3d(0.5, 0.5, 0.5);  // an outlier, weighted out
  const std::optional<Rigid3d> fit = FitRigid(a, b, {.weights = {1.0, 1.0, 1.0, 0.0}});
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(testing::AngleBetween(fit->rotation, b_from_a.rotation), 1e-9);
}

TEST(FitRigid, RefusesTooFewOrCollinearPoints) {
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_FALSE(FitRigid(two, two).has_value());
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  EXPECT_FALSE(FitRigid(line, line).has_value());
  // Collinear points: no rotation, by the absolute spread alone.
  const std::vector<Eigen::Vector3d> line3 = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_FALSE(FitRigid(line3, line3, {.min_spread_m = 0.01, .min_spread_ratio = 0.0}));
  // Points of weight 0 do not count towards the three.
  const std::vector<Eigen::Vector3d> triangle = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}};
  EXPECT_TRUE(FitRigid(triangle, triangle).has_value());
  EXPECT_FALSE(FitRigid(triangle, triangle, {.weights = {1.0, 1.0, 0.0}}).has_value());
}

// Spread 5 mm across a 1 m line: refused by min_spread_m = 0.01 and by a ratio of 0.1, accepted
// with both checks off or loose.
TEST(FitRigid, TheTwoSpreadChecksAreIndependent) {
  const std::vector<Eigen::Vector3d> thin = {
      {0, 0, 0}, {1, 0, 0}, {0.5, 0.005, 0}, {0.5, -0.005, 0}, {0.5, 0, 0.005}};
  EXPECT_FALSE(FitRigid(thin, thin, {.min_spread_m = 0.01, .min_spread_ratio = 0.0}));
  EXPECT_FALSE(FitRigid(thin, thin, {.min_spread_ratio = 0.1}));
  EXPECT_TRUE(FitRigid(thin, thin, {.min_spread_m = 0.001, .min_spread_ratio = 1e-6}));
  const std::optional<Rigid3d> fit = FitRigid(thin, thin, {.min_spread_ratio = 0.0});
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(testing::AngleBetween(fit->rotation, Eigen::Quaterniond::Identity()), 1e-9);
  EXPECT_LT(fit->translation.norm(), 1e-12);
}

TEST(FitRigid, RejectsMismatchedInputsAndBadOptions) {
  const std::vector<Eigen::Vector3d> three = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}};
  const std::vector<Eigen::Vector3d> two = {{0, 0, 0}, {0.1, 0, 0}};
  EXPECT_THROW(FitRigid(three, two), std::invalid_argument);
  EXPECT_THROW(FitRigid(three, three, {.weights = {1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(FitRigid(three, three, {.weights = {1.0, -1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(FitRigid(three, three, {.weights = {1.0, NAN, 1.0}}), std::invalid_argument);
  EXPECT_THROW(FitRigid(three, three, {.min_spread_m = -1.0}), std::invalid_argument);
  EXPECT_THROW(FitRigid(three, three, {.min_spread_ratio = 2.0}), std::invalid_argument);
  EXPECT_EQ(RigidFitOptions{}.Check(), "");
}

}  // namespace
}  // namespace hamilton
