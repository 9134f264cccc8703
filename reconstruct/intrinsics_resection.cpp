#include "reconstruct/intrinsics_resection.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include <ceres/autodiff_cost_function.h>
#include <ceres/covariance.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>

#include <Eigen/Geometry>

#include "core/error.h"
#include "reconstruct/reprojection_residual.h"

namespace hamilton {

std::string IntrinsicsResectionOptions::Check() const {
  if (std::isnan(principal_point_chi2)) return "intrinsics.principal_point_chi2 must be a number";
  if (std::isnan(distortion_chi2)) return "intrinsics.distortion_chi2 must be a number";
  return "";
}

namespace {

// The intrinsics a fit may free, in IntrinsicIndex order (the standard errors' order).
constexpr int kFreeable[] = {kFx, kFy, kCx, kCy, kK1, kK2};

// Which of kFreeable a fit frees.
struct Freed {
  bool principal_point = false;
  bool distortion = false;
  bool Has(int index) const {
    return index == kFx || index == kFy || ((index == kCx || index == kCy) && principal_point) ||
           ((index == kK1 || index == kK2) && distortion);
  }
};

struct Fit {
  Camera camera;
  double cost = 0.0;  // Ceres' final cost: half the sum of the robustified squared residuals
  std::array<double, 6> standard_error{};
};

// Noise variance per residual component of a fit (2 * cost is a sum of squares).
double Variance(const Camera& camera, const std::vector<Eigen::Vector3d>& points,
                const std::vector<Eigen::Vector2d>& pixels) {
  const double rms = ReprojectionRmsPx(camera, points, pixels);
  return std::max(1e-12, 0.5 * rms * rms);
}

// The standard errors of kFreed (0 for those held) after a solve of `problem`, or zeros.
std::array<double, 6> StandardErrors(ceres::Problem* problem, const double* intrinsics,
                                     const Freed& freed, double variance) {
  std::array<double, 6> out{};
  ceres::Covariance::Options options;
  options.algorithm_type = ceres::DENSE_SVD;
  options.num_threads = 1;
  ceres::Covariance covariance(options);
  const std::vector<std::pair<const double*, const double*>> blocks = {{intrinsics, intrinsics}};
  if (!covariance.Compute(blocks, problem)) return out;
  Eigen::Matrix<double, kNumIntrinsics, kNumIntrinsics, Eigen::RowMajor> c;
  if (!covariance.GetCovarianceBlock(intrinsics, intrinsics, c.data())) return out;
  for (int i = 0; i < 6; ++i)
    if (freed.Has(kFreeable[i]))
      out[i] = std::sqrt(std::max(0.0, variance * c(kFreeable[i], kFreeable[i])));
  return out;
}

// One robust solve from `start`: rotation, fx, fy, and the intrinsics `freed` and the centre
// when asked, with the freed intrinsics' standard errors when asked; nullopt when Ceres fails.
std::optional<Fit> Solve(const Camera& start, const std::vector<Eigen::Vector3d>& points,
                         const std::vector<Eigen::Vector2d>& pixels,
                         const ResectionOptions& options, bool center_free, const Freed& freed,
                         bool standard_errors = false) {
  Eigen::Quaterniond rotation = start.cam_from_world.rotation.normalized();
  Eigen::Vector3d center = start.CenterInWorld();
  std::array<double, kNumIntrinsics> intrinsics = start.intrinsics;
  ceres::Problem problem;
  for (size_t i = 0; i < points.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PoseIntrinsicsReprojectionError, 2, 4, 3, kNumIntrinsics>(
            new PoseIntrinsicsReprojectionError(points[i], pixels[i])),
        new ceres::HuberLoss(options.huber_px), rotation.coeffs().data(), center.data(),
        intrinsics.data());
  problem.SetManifold(rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  std::vector<int> held;
  for (int i = 0; i < kNumIntrinsics; ++i)
    if (!freed.Has(i)) held.push_back(i);
  problem.SetManifold(intrinsics.data(), new ceres::SubsetManifold(kNumIntrinsics, held));
  if (!center_free) problem.SetParameterBlockConstant(center.data());
  const std::optional<double> cost = SolveResectionProblem(&problem, options.max_iterations);
  bool finite = rotation.coeffs().allFinite() && center.allFinite();
  for (double value : intrinsics) finite = finite && std::isfinite(value);
  if (!cost || !finite || !(intrinsics[kFx] > 0.0 && intrinsics[kFy] > 0.0)) return std::nullopt;
  Fit fit;
  fit.camera = start;
  fit.camera.intrinsics = intrinsics;
  rotation.normalize();
  fit.camera.cam_from_world = Rigid3d(rotation, -(rotation * center));
  fit.cost = *cost;
  if (standard_errors)
    fit.standard_error =
        StandardErrors(&problem, intrinsics.data(), freed, Variance(fit.camera, points, pixels));
  return fit;
}

// The chi-square statistic of `more` (more parameters) against `fewer`.
double Gain(const Fit& fewer, const Fit& more, const std::vector<Eigen::Vector3d>& points,
            const std::vector<Eigen::Vector2d>& pixels) {
  return 2.0 * (fewer.cost - more.cost) / Variance(more.camera, points, pixels);
}

// Whether a fit with `gain` passes a test of threshold `chi2` (0: always; negative: never).
bool Passes(double gain, double chi2) { return chi2 == 0.0 || (chi2 > 0.0 && gain > chi2); }

}  // namespace

Camera ResectCameraAndIntrinsics(const Camera& camera,
                                 const std::vector<Eigen::Vector3d>& points_in_world,
                                 const std::vector<Eigen::Vector2d>& pixels,
                                 const ResectionOptions& resection,
                                 const IntrinsicsResectionOptions& options,
                                 IntrinsicsResectionSummary* summary) {
  for (const std::string& problem : {resection.Check(), options.Check()})
    CheckArgument(problem.empty(), problem);
  CheckArgument(points_in_world.size() == pixels.size(),
                "ResectCameraAndIntrinsics: one pixel per point is needed");
  IntrinsicsResectionSummary s;
  s.pose.points = static_cast<int>(points_in_world.size());
  std::optional<Fit> best;
  Freed freed;
  // Twelve parameters at most (rotation 3, six intrinsics, centre 3) need a margin of points.
  if (s.pose.points >= std::max(resection.min_points, 12))
    best = Solve(camera, points_in_world, pixels, resection, false, freed);
  // Each step frees more when a chi-square test says the data determine it (see the header).
  const auto try_more = [&](double chi2, Freed more, bool center_free, double* gain) {
    if (!best || chi2 < 0.0) return false;
    const std::optional<Fit> fit =
        Solve(best->camera, points_in_world, pixels, resection, center_free, more);
    if (!fit) return false;
    *gain = Gain(*best, *fit, points_in_world, pixels);
    if (!Passes(*gain, chi2)) return false;
    best = fit;
    freed = more;
    return true;
  };
  Freed with_point = freed;
  with_point.principal_point = true;
  s.principal_point_freed =
      try_more(options.principal_point_chi2, with_point, false, &s.principal_point_gain);
  Freed with_distortion = freed;
  with_distortion.distortion = true;
  s.distortion_freed =
      try_more(options.distortion_chi2, with_distortion, false, &s.distortion_gain);
  double center_gain = 0.0;
  s.pose.center_moved = try_more(resection.translation_chi2, freed, true, &center_gain);
  s.pose.solved = best.has_value();
  const Camera out = best ? best->camera : camera;
  // The standard errors of the fit taken (a solve from its own solution: Ceres stops at once).
  if (best) {
    const std::optional<Fit> again =
        Solve(best->camera, points_in_world, pixels, resection, s.pose.center_moved, freed, true);
    if (again) s.standard_error = again->standard_error;
  }
  s.pose.rms_px = ReprojectionRmsPx(out, points_in_world, pixels);
  if (summary) *summary = s;
  return out;
}

}  // namespace hamilton
