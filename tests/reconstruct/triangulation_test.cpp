#include "reconstruct/triangulation.h"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "tests/reconstruct/reconstruct_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

std::vector<PointView> Views(const Rig& rig, const Eigen::Vector3d& point, double noise_px,
                             std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<PointView> views;
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    const std::optional<Eigen::Vector2d> pixel = rig.cameras[c].Project(point);
    if (!pixel) continue;
    PointView view;
    view.camera = static_cast<int>(c);
    view.pixel = *pixel + Eigen::Vector2d(noise(*rng), noise(*rng));
    view.normalized = rig.cameras[c].UndistortToNormalized(view.pixel);
    views.push_back(view);
  }
  return views;
}

TEST(Triangulation, ExactWithoutNoise) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d point(u(rng), u(rng), 1.0 + u(rng));
    const std::vector<PointView> views = Views(rig, point, 0.0, &rng);
    const std::optional<Eigen::Vector3d> dlt = TriangulateDlt(rig, views);
    ASSERT_TRUE(dlt.has_value());
    EXPECT_LT((*dlt - point).norm(), 1e-9);
    const std::optional<TriangulatedPoint> refined = Triangulate(rig, views);
    ASSERT_TRUE(refined.has_value());
    EXPECT_LT((refined->point_in_world - point).norm(), 1e-10);
    EXPECT_LT(refined->rms_px, 1e-8);
    EXPECT_LT(refined->rms_ray_distance_m, 1e-9);
  }
}

// Stopping where the extrapolated next step is below the tolerance skips the step that only
// confirms convergence: the point moves less than the tolerance from the fully refined one.
TEST(Triangulation, ExtrapolatedStopAgreesWithEveryStep) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TriangulationOptions every_step;
  every_step.stop_on_extrapolated_step = false;
  const TriangulationOptions extrapolated;
  ASSERT_TRUE(extrapolated.stop_on_extrapolated_step);  // the default
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d point(u(rng), u(rng), 1.0 + u(rng));
    std::vector<PointView> views = Views(rig, point, 0.2, &rng);  // a centroid's noise
    views.resize(2 + i % 7);                                      // 2 to 8 views
    const std::optional<TriangulatedPoint> a = Triangulate(rig, views, every_step);
    const std::optional<TriangulatedPoint> b = Triangulate(rig, views, extrapolated);
    ASSERT_TRUE(a && b);
    EXPECT_LT((a->point_in_world - b->point_in_world).norm(), extrapolated.step_tolerance_m);
    EXPECT_NEAR(a->rms_px, b->rms_px, 1e-6);
  }
}

TEST(Triangulation, TwoViewsSuffice) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(2);
  const Eigen::Vector3d point(0.3, -0.2, 1.4);
  std::vector<PointView> views = Views(rig, point, 0.0, &rng);
  views.resize(2);
  const std::optional<TriangulatedPoint> p = Triangulate(rig, views);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT((p->point_in_world - point).norm(), 1e-9);
  views.resize(1);
  EXPECT_FALSE(Triangulate(rig, views).has_value());
}

// With Gaussian pixel noise sigma the error covariance is sigma^2 (J^T J)^-1 to first order: the
// measured RMS error must agree with the predicted one, and the reprojection residuals must have
// the chi-square mean (2n - 3) sigma^2.
TEST(Triangulation, ErrorConsistentWithNoise) {
  const Rig rig = testing::RingRig(8);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  const double sigma = 0.3;
  double sum_error = 0.0, sum_predicted = 0.0, sum_residual = 0.0, sum_dof = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d point(u(rng), u(rng), 1.0 + u(rng));
    const std::vector<PointView> views = Views(rig, point, sigma, &rng);
    const std::optional<TriangulatedPoint> p = Triangulate(rig, views);
    ASSERT_TRUE(p.has_value());
    sum_error += (p->point_in_world - point).squaredNorm();
    // Numeric Jacobian of the projections at the truth.
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    for (const PointView& v : views) {
      Eigen::Matrix<double, 2, 3> j;
      for (int k = 0; k < 3; ++k) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[k] = 1e-6;
        j.col(k) = (*rig.cameras[v.camera].Project(point + d) -
                    *rig.cameras[v.camera].Project(point - d)) /
                   2e-6;
      }
      jtj += j.transpose() * j;
    }
    sum_predicted += sigma * sigma * jtj.inverse().trace();
    sum_residual += p->rms_px * p->rms_px * views.size();
    sum_dof += 2.0 * views.size() - 3.0;
  }
  const double ratio = std::sqrt(sum_error / sum_predicted);
  EXPECT_GT(ratio, 0.93);
  EXPECT_LT(ratio, 1.07);
  const double sigma_hat = std::sqrt(sum_residual / sum_dof);
  EXPECT_NEAR(sigma_hat, sigma, 0.02 * sigma);
}

// The projections a triangulation reports are the refined point's pixels in its views' cameras,
// and its residuals their distances to the measured pixels.
TEST(Triangulation, PixelsAreTheRefinedPointsProjections) {
  const Rig rig = testing::RingRig(8);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TriangulatedPoint p;
  for (int i = 0; i < 50; ++i) {
    std::vector<PointView> views =
        Views(rig, Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng)), 0.3, &rng);
    views.resize(2 + i % 7);
    ASSERT_TRUE(Triangulate(rig, geometry, views, {}, &p));  // reused: its buffers refilled
    ASSERT_EQ(p.pixels.size(), views.size());
    for (size_t v = 0; v < views.size(); ++v) {
      const Eigen::Vector2d projected = *rig.cameras[views[v].camera].Project(p.point_in_world);
      EXPECT_LT((p.pixels[v] - projected).norm(), 1e-9);
      EXPECT_DOUBLE_EQ(p.residuals_px[v], (p.pixels[v] - views[v].pixel).norm());
    }
  }
}

TEST(Triangulation, BehindTheCamerasFails) {
  const Rig rig = testing::RingRig(2);
  std::mt19937 rng(4);
  std::vector<PointView> views = Views(rig, Eigen::Vector3d(0, 0, 1), 0.0, &rng);
  ASSERT_EQ(views.size(), 2u);
  EXPECT_FALSE(EvaluatePoint(rig, views, rig.cameras[0].CenterInWorld() * 3.0, {}).has_value());
}

}  // namespace
}  // namespace hamilton
