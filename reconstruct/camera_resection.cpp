#include "reconstruct/camera_resection.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include <ceres/autodiff_cost_function.h>
#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Geometry>

#include "core/error.h"
#include "reconstruct/reprojection_residual.h"

namespace hamilton {

std::string ResectionOptions::Check() const {
  if (!(huber_px > 0.0)) return "resection.huber_px must be positive";
  if (max_iterations < 1) return "resection.max_iterations must be at least 1";
  if (min_points < 6) return "resection.min_points must be at least 6";
  if (std::isnan(translation_chi2)) return "resection.translation_chi2 must be a number";
  return "";
}

std::optional<double> SolveResectionProblem(ceres::Problem* problem, int max_iterations) {
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = max_iterations;
  solver.logging_type = ceres::SILENT;
  solver.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, problem, &summary);
  if (!summary.IsSolutionUsable()) return std::nullopt;
  return summary.final_cost;
}

double ReprojectionRmsPx(const Camera& camera, const std::vector<Eigen::Vector3d>& points,
                         const std::vector<Eigen::Vector2d>& pixels) {
  double sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    const std::optional<Eigen::Vector2d> projected = camera.Project(points[i]);
    if (!projected) continue;
    sum += (*projected - pixels[i]).squaredNorm();
    ++n;
  }
  return n > 0 ? std::sqrt(sum / n) : 0.0;
}

namespace {

// One robust solve from `start`, the centre held fixed or free; the pose and Ceres' final cost
// (half the sum of the robustified squared residuals), or nullopt when Ceres fails.
std::optional<std::pair<Rigid3d, double>> Solve(const Camera& camera, const Rigid3d& start,
                                                const std::vector<Eigen::Vector3d>& points,
                                                const std::vector<Eigen::Vector2d>& pixels,
                                                const ResectionOptions& options, bool center_free) {
  Eigen::Quaterniond rotation = start.rotation.normalized();
  Eigen::Vector3d center = start.InverseTranslation();
  ceres::Problem problem;
  for (size_t i = 0; i < points.size(); ++i)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<PoseReprojectionError, 2, 4, 3>(
            new PoseReprojectionError(camera.intrinsics.data(), points[i], pixels[i])),
        new ceres::HuberLoss(options.huber_px), rotation.coeffs().data(), center.data());
  problem.SetManifold(rotation.coeffs().data(), new ceres::EigenQuaternionManifold);
  if (!center_free) problem.SetParameterBlockConstant(center.data());
  const std::optional<double> cost = SolveResectionProblem(&problem, options.max_iterations);
  if (!cost || !rotation.coeffs().allFinite() || !center.allFinite()) return std::nullopt;
  rotation.normalize();
  return std::make_pair(Rigid3d(rotation, -(rotation * center)), *cost);
}

}  // namespace

Rigid3d ResectCamera(const Camera& camera, const std::vector<Eigen::Vector3d>& points_in_world,
                     const std::vector<Eigen::Vector2d>& pixels, const ResectionOptions& options,
                     ResectionSummary* summary) {
  const std::string problem_text = options.Check();
  CheckArgument(problem_text.empty(), problem_text);
  CheckArgument(points_in_world.size() == pixels.size(),
                "ResectCamera: one pixel per point is needed");
  ResectionSummary s;
  s.points = static_cast<int>(points_in_world.size());
  Rigid3d pose = camera.cam_from_world;
  if (s.points >= options.min_points) {
    const auto fixed = options.translation_chi2 != 0.0
                           ? Solve(camera, pose, points_in_world, pixels, options, false)
                           : std::nullopt;
    const auto free =
        options.translation_chi2 >= 0.0
            ? Solve(camera, fixed ? fixed->first : pose, points_in_world, pixels, options, true)
            : std::nullopt;
    s.solved = fixed || free;
    if (fixed) pose = fixed->first;
    if (free) {
      // Noise variance per residual component from the free fit; 2 * cost is the sum of squares.
      Camera solved = camera;
      solved.cam_from_world = free->first;
      const double rms = ReprojectionRmsPx(solved, points_in_world, pixels);
      const double variance = std::max(1e-12, 0.5 * rms * rms);
      const double gain = fixed ? 2.0 * (fixed->second - free->second) / variance : 0.0;
      if (!fixed || gain > options.translation_chi2) {
        pose = free->first;
        s.center_moved = true;
      }
    }
  }
  Camera solved = camera;
  solved.cam_from_world = pose;
  s.rms_px = ReprojectionRmsPx(solved, points_in_world, pixels);
  if (summary) *summary = s;
  return pose;
}

}  // namespace hamilton
