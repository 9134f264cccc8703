#include "solve/ik_problem.h"

#include <cmath>

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include "core/error.h"
#include "solve/dense_ik_solver.h"
#include "solve/marker_cost.h"

namespace hamilton {

std::string IkOptions::Check() const {
  if (!(loss_scale_m > 0.0) || !std::isfinite(loss_scale_m))
    return "IkOptions::loss_scale_m must be positive (metres)";
  if (!(rotation_prior_m_per_rad >= 0.0) || !std::isfinite(rotation_prior_m_per_rad))
    return "IkOptions::rotation_prior_m_per_rad must be >= 0";
  if (!(rest_prior_m_per_rad >= 0.0) || !std::isfinite(rest_prior_m_per_rad))
    return "IkOptions::rest_prior_m_per_rad must be >= 0";
  if (max_iterations < 1) return "IkOptions::max_iterations must be >= 1";
  if (!(function_tolerance >= 0.0) || !(gradient_tolerance >= 0.0) || !(parameter_tolerance >= 0.0))
    return "IkOptions tolerances must be >= 0";
  if (min_visible_markers < 1) return "IkOptions::min_visible_markers must be >= 1";
  if (!(joint_limit_m_per_rad > 0.0) || !std::isfinite(joint_limit_m_per_rad))
    return "IkOptions::joint_limit_m_per_rad must be positive";
  for (const IkJointLimit& limit : joint_limits) {
    const std::string problem = limit.Check();
    if (!problem.empty()) return problem;
  }
  return "";
}

namespace {

std::unique_ptr<ceres::LossFunction> MakeLoss(IkLoss loss, double scale) {
  switch (loss) {
    case IkLoss::kHuber:
      return std::make_unique<ceres::HuberLoss>(scale);
    case IkLoss::kCauchy:
      return std::make_unique<ceres::CauchyLoss>(scale);
    case IkLoss::kTrivial:
      break;
  }
  return nullptr;
}

bool Finite(const Eigen::Vector3d& p) { return p.allFinite(); }

}  // namespace

IkProblem::IkProblem(const Skeleton& skeleton, const IkOptions& options)
    : skeleton_(skeleton), options_(options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const std::string skeleton_problem = skeleton.Check();
  CheckArgument(skeleton_problem.empty(), "IkProblem: " + skeleton_problem);

  const int num_segments = static_cast<int>(skeleton.segments.size());
  driven_.assign(num_segments, false);
  std::vector<int> own_markers(num_segments, 0);
  for (const MarkerAttachment& m : skeleton.markers) {
    if (!(m.weight > 0.0)) continue;
    ++own_markers[m.segment];
    for (int s = m.segment; s >= 0; s = skeleton.segments[s].parent) driven_[s] = true;
  }
  for (const IkJointLimit& limit : options.joint_limits)
    CheckArgument(limit.segment > 0 && limit.segment < num_segments,
                  "IkOptions::joint_limits: segment index out of range (or the root)");
  // The rest prior where the segment's own markers cannot fix its rotation (fewer than 3), and on
  // the child of such a segment, which shares the undetermined directions (the thorax below
  // marker-less spine segments: without it the smallest rotation would put the whole bend into
  // the thorax). The root's rotation relative to the world has no preferred value.
  std::vector<bool> rest_prior(num_segments, false);
  for (int s = 1; s < num_segments; ++s) {
    const int parent = skeleton.segments[s].parent;
    rest_prior[s] = driven_[s] && options.rest_prior_m_per_rad > 0.0 &&
                    (own_markers[s] < 3 || own_markers[parent] < 3);
  }
  visible_.assign(skeleton.markers.size(), false);
  if (options.solver == IkSolver::kCeres) {
    BuildCeresProblem(rest_prior);
    return;
  }
  DenseIkLayout layout;
  layout.driven = driven_;
  layout.rotation_prior_m_per_rad = options.rotation_prior_m_per_rad;
  for (const bool r : rest_prior)
    layout.rest_prior.push_back(r ? options.rest_prior_m_per_rad : 0.0);
  dense_ = std::make_unique<DenseIkSolver>(skeleton, options, std::move(layout));
}

void IkProblem::BuildCeresProblem(const std::vector<bool>& rest_prior) {
  const Skeleton& skeleton = skeleton_;
  const IkOptions& options = options_;
  const int num_segments = static_cast<int>(skeleton.segments.size());
  const int num_markers = static_cast<int>(skeleton.markers.size());
  rotations_.assign(4 * num_segments, 0.0);
  prior_targets_.assign(4 * num_segments, 0.0);
  for (int s = 0; s < num_segments; ++s) rotations_[4 * s + 3] = prior_targets_[4 * s + 3] = 1.0;
  observed_.assign(3 * num_markers, 0.0);

  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.enable_fast_removal = true;
  problem_ = std::make_unique<ceres::Problem>(problem_options);
  loss_ = MakeLoss(options.loss, options.loss_scale_m);
  quaternion_manifold_ = std::make_unique<ceres::EigenQuaternionManifold>();

  problem_->AddParameterBlock(root_translation_, 3);
  for (int s = 0; s < num_segments; ++s) {
    if (!driven_[s]) continue;
    problem_->AddParameterBlock(&rotations_[4 * s], 4, quaternion_manifold_.get());
    if (options.rotation_prior_m_per_rad > 0.0) {
      prior_costs_.push_back(
          RotationPriorCost::Create(options.rotation_prior_m_per_rad, &prior_targets_[4 * s]));
      problem_->AddResidualBlock(prior_costs_.back().get(), nullptr, &rotations_[4 * s]);
    }
    if (rest_prior[s]) {
      prior_costs_.push_back(RotationPriorCost::Create(options.rest_prior_m_per_rad, identity_));
      problem_->AddResidualBlock(prior_costs_.back().get(), nullptr, &rotations_[4 * s]);
    }
  }

  for (const IkJointLimit& limit : options.joint_limits) {
    if (!driven_[limit.segment]) continue;
    prior_costs_.push_back(JointLimitCost::Create(options.joint_limit_m_per_rad, limit));
    problem_->AddResidualBlock(prior_costs_.back().get(), nullptr, &rotations_[4 * limit.segment]);
  }

  marker_costs_.resize(num_markers);
  marker_blocks_.resize(num_markers);
  marker_residuals_.assign(num_markers, nullptr);
  for (int m = 0; m < num_markers; ++m) {
    if (!(skeleton.markers[m].weight > 0.0)) continue;
    marker_costs_[m] = MakeMarkerCost(skeleton, m, &observed_[3 * m]);
    marker_blocks_[m].push_back(root_translation_);
    for (const int s : SegmentChain(skeleton, skeleton.markers[m].segment))
      marker_blocks_[m].push_back(&rotations_[4 * s]);
  }
}

IkProblem::~IkProblem() = default;

void IkProblem::SetActive(int marker, bool active) {
  ceres::ResidualBlockId& id = marker_residuals_[marker];
  if (active && id == nullptr) {
    id = problem_->AddResidualBlock(marker_costs_[marker].get(), loss_.get(),
                                    marker_blocks_[marker]);
  } else if (!active && id != nullptr) {
    problem_->RemoveResidualBlock(id);
    id = nullptr;
  }
}

void IkProblem::SolveWithCeres(int max_iterations, IkFrameSummary* summary) {
  ceres::Solver::Options solver_options;
  solver_options.minimizer_type = ceres::TRUST_REGION;
  solver_options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  // A few dozen tangent dimensions and a dense J^T J (every marker depends on the root): dense
  // Cholesky of the normal equations is about twice as fast as dense QR here, and the prior keeps
  // J^T J positive definite.
  solver_options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  solver_options.max_num_iterations = max_iterations;
  solver_options.function_tolerance = options_.function_tolerance;
  solver_options.gradient_tolerance = options_.gradient_tolerance;
  solver_options.parameter_tolerance = options_.parameter_tolerance;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary ceres_summary;
  ceres::Solve(solver_options, problem_.get(), &ceres_summary);
  summary->iterations = static_cast<int>(ceres_summary.iterations.size()) - 1;
  summary->converged = ceres_summary.termination_type == ceres::CONVERGENCE;
  summary->initial_cost = ceres_summary.initial_cost;
  summary->final_cost = ceres_summary.final_cost;
}

IkFrameSummary IkProblem::Solve(const std::vector<Eigen::Vector3d>& observed_in_world,
                                SkeletonPose& pose, int max_iterations) {
  const int num_segments = static_cast<int>(skeleton_.segments.size());
  const int num_markers = static_cast<int>(skeleton_.markers.size());
  CheckArgument(static_cast<int>(observed_in_world.size()) == num_markers,
                "IkProblem::Solve: one observation per skeleton marker expected");
  CheckArgument(static_cast<int>(pose.rotations.size()) == num_segments,
                "IkProblem::Solve: one rotation per segment expected");
  const int iterations = max_iterations < 0 ? options_.max_iterations : max_iterations;

  IkFrameSummary summary;
  for (int m = 0; m < num_markers; ++m) {
    visible_[m] = skeleton_.markers[m].weight > 0.0 && Finite(observed_in_world[m]);
    if (visible_[m]) ++summary.visible_markers;
  }
  if (summary.visible_markers < options_.min_visible_markers) return summary;
  for (Eigen::Quaterniond& q : pose.rotations) q.normalize();
  summary.solved = true;

  if (dense_ != nullptr) {
    const DenseIkResult result = dense_->Solve(observed_in_world, visible_, pose, iterations);
    summary.iterations = result.iterations;
    summary.converged = result.converged;
    summary.initial_cost = result.initial_cost;
    summary.final_cost = result.final_cost;
    summary.marker_rmse_m = std::sqrt(result.marker_sq_sum_m2 / summary.visible_markers);
    return summary;
  }

  for (int m = 0; m < num_markers; ++m) {
    if (visible_[m]) Eigen::Map<Eigen::Vector3d>{&observed_[3 * m]} = observed_in_world[m];
    SetActive(m, visible_[m]);
  }
  Eigen::Map<Eigen::Vector3d>{root_translation_} = pose.root_translation;
  for (int s = 0; s < num_segments; ++s) {
    Eigen::Map<Eigen::Quaterniond>{&rotations_[4 * s]} = pose.rotations[s];
    Eigen::Map<Eigen::Quaterniond>{&prior_targets_[4 * s]} = pose.rotations[s];
  }
  SolveWithCeres(iterations, &summary);
  pose.root_translation = Eigen::Map<const Eigen::Vector3d>(root_translation_);
  for (int s = 0; s < num_segments; ++s)
    pose.rotations[s] = Eigen::Map<const Eigen::Quaterniond>(&rotations_[4 * s]).normalized();

  const std::vector<Eigen::Vector3d> solved = MarkerPositions(skeleton_, pose);
  double sum_sq = 0.0;
  for (int m = 0; m < num_markers; ++m)
    if (visible_[m]) sum_sq += (solved[m] - observed_in_world[m]).squaredNorm();
  summary.marker_rmse_m = std::sqrt(sum_sq / summary.visible_markers);
  return summary;
}

}  // namespace hamilton
