#include "reconstruct/triangulation.h"

#include <limits>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "synthetic/rig_generator.h"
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

// The views of `point` in the cameras of `rig` that see it safely (synthetic/rig_generator.h),
// with Gaussian pixel noise.
std::vector<PointView> SafeViews(const Rig& rig, const Eigen::Vector3d& point, double noise_px,
                                 std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, noise_px);
  std::vector<PointView> views;
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    const Camera& camera = rig.cameras[c];
    Eigen::Vector2d pixel;
    if (!ProjectsSafely(camera, camera.cam_from_world * point, &pixel)) continue;
    PointView view;
    view.camera = static_cast<int>(c);
    view.pixel = pixel + Eigen::Vector2d(noise(*rng), noise(*rng));
    view.normalized = camera.UndistortToNormalized(view.pixel);
    views.push_back(view);
  }
  return views;
}

// Refinement to convergence (tolerance far below the differences measured), exact or linearised.
Eigen::Vector3d Optimum(const Rig& rig, const std::vector<PointView>& views, bool linearized) {
  TriangulationOptions options;
  options.linearize_distortion = linearized;
  options.stop_on_extrapolated_step = false;
  options.step_tolerance_m = 1e-15;
  options.max_iterations = 30;
  Eigen::Vector3d x = *TriangulateDlt(rig, views);
  EXPECT_TRUE(RefineTriangulation(rig, views, options, &x));
  return x;
}

// A bound of the second derivative of OpenCV's distortion (k4..k6 = 0) as a bilinear map, over
// the normalised points within `radius` of the centre: the radial part n rho(|n|^2) has second
// derivatives up to 6 |rho'| r + 4 |rho''| r^3 per component, the tangential part (quadratic)
// up to 8 (|p1| + |p2|); sqrt(2) for the two components.
double DistortionSecondDerivativeBound(const Camera& camera, double radius) {
  const auto& k = camera.intrinsics;
  const double s = radius * radius;
  const double d_rho =
      std::abs(k[kK1]) + 2.0 * std::abs(k[kK2]) * s + 3.0 * std::abs(k[kK3]) * s * s;
  const double dd_rho = 2.0 * std::abs(k[kK2]) + 6.0 * std::abs(k[kK3]) * s;
  return std::sqrt(2.0) * (6.0 * d_rho * radius + 4.0 * dd_rho * radius * s +
                           8.0 * (std::abs(k[kP1]) + std::abs(k[kP2])));
}

// How far the linearised optimum x_lin can lie from the pixel-space one. Per view, with the
// normalised residual d = n(x_lin) - m, f the larger focal length, L the distortion's second
// derivative bound and W = diag(f) D'(m): the pixel residual r differs from the linearised
// a = W d by at most f L |d|^2 / 2, and its Jacobian from W J_n by f L |d| |J_n| (J_n = d n /
// d x). The pixel-space gradient at x_lin (where the linearised one vanishes) is therefore at
// most G = sum |J_n| (f L |d| (|a| + f L |d|^2 / 2) + |W| f L |d|^2 / 2), and the optima differ
// by at most |H^-1| G to first order (H = sum J^T J of the pixel residuals); twice that for the
// neglected higher orders.
double LinearizationBound(const Rig& rig, const std::vector<PointView>& views,
                          const Eigen::Vector3d& x_lin) {
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  double gradient = 0.0;
  for (const PointView& view : views) {
    const Camera& camera = rig.cameras[view.camera];
    const Eigen::Vector3d p = camera.cam_from_world * x_lin;
    const Eigen::Vector2d n = p.head<2>() / p.z();
    const double d = (n - view.normalized).norm();
    Eigen::Matrix<double, 2, 3> j_n;
    j_n << 1.0 / p.z(), 0.0, -n.x() / p.z(), 0.0, 1.0 / p.z(), -n.y() / p.z();
    j_n = j_n * camera.cam_from_world.RotationMatrix();
    Eigen::Matrix2d d_distorted;
    DistortWithJacobian(camera.intrinsics.data(), view.normalized, &d_distorted);
    const Eigen::Matrix2d w = Eigen::Vector2d(camera.fx(), camera.fy()).asDiagonal() * d_distorted;
    const double f = std::max(camera.fx(), camera.fy());
    const double l = DistortionSecondDerivativeBound(camera, view.normalized.norm() + d);
    const double a = (w * (n - view.normalized)).norm();
    const double w_norm = w.operatorNorm();
    gradient +=
        j_n.operatorNorm() * (f * l * d * (a + 0.5 * f * l * d * d) + w_norm * 0.5 * f * l * d * d);
    h += (w * j_n).transpose() * (w * j_n);
  }
  return 2.0 * h.inverse().operatorNorm() * gradient;
}

// The linearised refinement's minimum lies within the bound of the pixel-space one, on synthetic
// rigs (their lenses: k1 in [-0.10, -0.05]) and on strongly distorted ones (k1 down to -0.4), at
// a centroid's noise and far beyond it.
TEST(Triangulation, LinearizedDistortionNearThePixelOptimum) {
  for (const double k1_min : {-0.10, -0.4}) {
    SyntheticRigOptions rig_options;
    rig_options.k1_min = k1_min;
    rig_options.k2_max = k1_min < -0.2 ? 0.1 : rig_options.k2_max;
    for (const double noise_px : {0.2, 1.0}) {
      double max_distance = 0.0, max_ratio = 0.0;
      for (uint64_t seed = 1; seed <= 10; ++seed) {
        const Rig rig = GenerateSyntheticRig(rig_options, seed);
        std::mt19937 rng(static_cast<uint32_t>(seed));
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        for (int i = 0; i < 100; ++i) {
          const Eigen::Vector3d truth(u(rng), u(rng), 1.0 + u(rng));
          std::vector<PointView> views = SafeViews(rig, truth, noise_px, &rng);
          if (views.size() < 2) continue;
          views.resize(2 + i % (views.size() - 1));  // 2 to every view
          const Eigen::Vector3d exact = Optimum(rig, views, false);
          const Eigen::Vector3d linearized = Optimum(rig, views, true);
          const double distance = (exact - linearized).norm();
          const double bound = LinearizationBound(rig, views, linearized);
          EXPECT_LE(distance, bound) << "seed " << seed << " point " << i;
          max_distance = std::max(max_distance, distance);
          max_ratio = std::max(max_ratio, distance / bound);
        }
      }
      std::printf("k1 >= %.2f, %.1f px noise: max distance %.3g m, max distance / bound %.3f\n",
                  k1_min, noise_px, max_distance, max_ratio);
    }
  }
}

// Without distortion the linearisation is exact: both refinements reach the same minimum.
TEST(Triangulation, LinearizedIsExactWithoutDistortion) {
  SyntheticRigOptions rig_options;
  rig_options.k1_min = rig_options.k1_max = 0.0;
  rig_options.k2_max = rig_options.tangential_max = 0.0;
  const Rig rig = GenerateSyntheticRig(rig_options, 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const std::vector<PointView> views =
        SafeViews(rig, Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng)), 1.0, &rng);
    if (views.size() < 2) continue;
    EXPECT_LT((Optimum(rig, views, true) - Optimum(rig, views, false)).norm(), 1e-12);
  }
}

// The pipeline's refinement (linearised, stopped by the default tolerance) against the
// pixel-space optimum: within the linearisation's bound plus the stopping tolerance.
TEST(Triangulation, DefaultRefinementNearThePixelOptimum) {
  const TriangulationOptions defaults;
  ASSERT_TRUE(defaults.linearize_distortion);
  const Rig rig = GenerateSyntheticRig(SyntheticRigOptions(), 7);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TriangulatedPoint p;
  for (int i = 0; i < 500; ++i) {
    const std::vector<PointView> views =
        SafeViews(rig, Eigen::Vector3d(u(rng), u(rng), 1.0 + u(rng)), 0.2, &rng);
    if (views.size() < 2) continue;
    ASSERT_TRUE(Triangulate(rig, geometry, views, defaults, &p));
    const Eigen::Vector3d exact = Optimum(rig, views, false);
    EXPECT_LE((p.point_in_world - exact).norm(),
              LinearizationBound(rig, views, p.point_in_world) + defaults.step_tolerance_m);
  }
}

// A refinement from a start near the minimum (a prediction: up to 5 mm off, more than a marker's
// constant-velocity prediction misses by at 240 Hz) reaches the point the linear start reaches:
// each stops within the step tolerance of the same minimum.
TEST(Triangulation, StartNearTheMinimumReachesTheSamePoint) {
  const Rig rig = GenerateSyntheticRig(SyntheticRigOptions(), 11);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  const TriangulationOptions options;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  TriangulatedPoint from_linear, from_start;
  int tested = 0;
  for (int i = 0; i < 500; ++i) {
    const Eigen::Vector3d truth(u(rng), u(rng), 1.0 + u(rng));
    const std::vector<PointView> views = SafeViews(rig, truth, 0.3, &rng);
    if (views.size() < 2) continue;
    const Eigen::Vector3d start = truth + 0.005 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    ASSERT_TRUE(Triangulate(rig, geometry, views, options, &from_linear));
    ASSERT_TRUE(Triangulate(rig, geometry, views, options, &from_start, &start));
    EXPECT_LT((from_linear.point_in_world - from_start.point_in_world).norm(),
              2.0 * options.step_tolerance_m);
    EXPECT_NEAR(from_linear.rms_px, from_start.rms_px, 1e-6);
    ++tested;
  }
  EXPECT_GT(tested, 400);
}

// A view whose normalised point is not finite (a centroid off the lens's valid field) fails the
// triangulation with a start as it does without one, in both refinements.
TEST(Triangulation, NonFiniteViewFailsWithAStartToo) {
  const Rig rig = GenerateSyntheticRig(SyntheticRigOptions(), 11);
  const RigGeometry geometry = ComputeRigGeometry(rig);
  std::mt19937 rng(12);
  const Eigen::Vector3d truth(0.1, -0.2, 1.1);
  std::vector<PointView> views = SafeViews(rig, truth, 0.3, &rng);
  ASSERT_GE(views.size(), 3u);
  views[1].normalized.x() = std::numeric_limits<double>::quiet_NaN();
  TriangulatedPoint out;
  for (const bool linearize : {true, false}) {
    TriangulationOptions options;
    options.linearize_distortion = linearize;
    EXPECT_FALSE(Triangulate(rig, geometry, views, options, &out)) << linearize;
    EXPECT_FALSE(Triangulate(rig, geometry, views, options, &out, &truth)) << linearize;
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
