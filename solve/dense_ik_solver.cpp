#include "solve/dense_ik_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/error.h"

namespace hamilton {

namespace {

// rho(s), rho'(s) of IkOptions' loss (Ceres's HuberLoss and CauchyLoss with a = scale).
void Loss(IkLoss loss, double scale, double s, double* rho, double* rho1) {
  const double b = scale * scale;
  switch (loss) {
    case IkLoss::kHuber:
      if (s > b) {
        const double r = std::sqrt(s);
        *rho = 2.0 * scale * r - b;
        *rho1 = std::max(std::numeric_limits<double>::min(), scale / r);
        return;
      }
      break;
    case IkLoss::kCauchy: {
      const double sum = 1.0 + s / b;
      *rho = b * std::log(sum);
      *rho1 = std::max(std::numeric_limits<double>::min(), 1.0 / sum);
      return;
    }
    case IkLoss::kTrivial:
      break;
  }
  *rho = s;
  *rho1 = 1.0;
}

// Ceres's Levenberg-Marquardt constants (TrustRegionMinimizer, LevenbergMarquardtStrategy).
constexpr double kInitialRadius = 1e4;
constexpr double kMaxRadius = 1e16;
constexpr double kMinRadius = 1e-32;
constexpr double kMinRelativeDecrease = 1e-3;
constexpr double kMinDiagonal = 1e-6;
constexpr double kMaxDiagonal = 1e32;

// The lower Cholesky factor L of the symmetric positive definite `a` (lower triangle read) in its
// lower triangle, column by column (one matrix-vector product each); false when `a` is not
// positive definite. At the ~50-70 unknowns of a skeleton the whole solve is 1.4x faster with it
// than with Eigen::LLT's blocked factorisation, whose block bookkeeping dominates at that size
// (10,100 against 7,100 frames/s of CPU time, tests/solve/humanoid_ik_test.cpp's walk,
// `taskset -c 1 build/tests/solve/solve_humanoid_ik_test --gtest_filter='*Walk*'`).
bool CholeskyInPlace(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index rest = n - k;
    if (k > 0)
      a.col(k).tail(rest).noalias() -= a.bottomLeftCorner(rest, k) * a.row(k).head(k).transpose();
    const double pivot = a(k, k);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    a.col(k).tail(rest) /= std::sqrt(pivot);
  }
  return true;
}

}  // namespace

DenseIkSolver::DenseIkSolver(const Skeleton& skeleton, const IkOptions& options,
                             DenseIkLayout layout)
    : skeleton_(skeleton), options_(options), layout_(std::move(layout)) {
  const int num_segments = static_cast<int>(skeleton.segments.size());
  CheckArgument(static_cast<int>(layout_.driven.size()) == num_segments &&
                    static_cast<int>(layout_.rest_prior.size()) == num_segments,
                "DenseIkSolver: one layout entry per segment expected");
  block_.assign(num_segments, -1);
  for (int s = 0; s < num_segments; ++s) {
    if (!layout_.driven[s]) continue;
    block_[s] = dimension_;
    dimension_ += 3;
  }
  for (int m = 0; m < static_cast<int>(skeleton.markers.size()); ++m) {
    const MarkerAttachment& a = skeleton.markers[m];
    if (!(a.weight > 0.0)) continue;
    markers_.push_back({m, a.segment, a.weight});
  }
  for (const IkJointLimit& limit : options.joint_limits) {
    if (!layout_.driven[limit.segment]) continue;
    limit_costs_.emplace_back(options.joint_limit_m_per_rad, limit);
    limit_segments_.push_back(limit.segment);
  }
  for (Normal* n : {&current_, &candidate_}) {
    n->jtj.resize(dimension_, dimension_);
    n->jtr.resize(dimension_);
  }
  moments_.resize(num_segments);
  damped_.resize(dimension_, dimension_);
  step_.resize(dimension_);
}

// Marker m: r = w (p - y) with Jacobian w [I, [o_0 - p]_x, ..., [o_k - p]_x] over its chain
// (solve/chain_jacobian.h), both scaled by sqrt(rho'); write a = alpha^2 = w^2 rho'. J^T J's
// block of two chain segments s (below) and u (s or an ancestor of s) is
//
//   sum_m a_m [o_u - p_m]_x^T [o_s - p_m]_x = sum_m a_m ((o_u - p_m).(o_s - p_m) I - (o_u - p_m)
//   (o_s - p_m)^T)
//
// over the markers m below s (on s or its descendants), so it needs only the moments of those
// markers, sum a, sum a p and sum a p p^T (points taken relative to the root's origin, which keeps
// the sums small): they are accumulated up the tree once per evaluation, and every block costs
// O(1) instead of O(markers) (the composite-body trick of rigid-body dynamics). J^T r likewise
// from sum alpha r and sum alpha r x p.
void DenseIkSolver::AddMarker(const MarkerTerm& term, const Eigen::Vector3d& observed,
                              Normal* normal) {
  const Eigen::Vector3d p =
      frames_.origin_in_world[term.segment] +
      frames_.world_from_segment[term.segment] * skeleton_.markers[term.marker].offset_in_segment;
  const Eigen::Vector3d d = p - observed;
  const Eigen::Vector3d r = term.weight * d;
  double rho = 0.0, rho1 = 1.0;
  Loss(options_.loss, options_.loss_scale_m, r.squaredNorm(), &rho, &rho1);
  normal->cost += 0.5 * rho;
  normal->marker_sq_sum += d.squaredNorm();
  const double sqrt_rho1 = std::sqrt(rho1);
  const double alpha = term.weight * sqrt_rho1, a = alpha * alpha;
  const Eigen::Vector3d x = p - frames_.origin_in_world[0];
  const Eigen::Vector3d alpha_r = alpha * sqrt_rho1 * r;
  Moments& m = moments_[term.segment];
  m.weight += a;
  m.first += a * x;
  m.second.noalias() += a * x * x.transpose();
  m.residual += alpha_r;
  m.residual_moment += alpha_r.cross(x);
}

void DenseIkSolver::AddMarkers(Normal* normal) {
  std::fill(moments_.begin(), moments_.end(), Moments{});
  for (const MarkerTerm& term : markers_)
    if ((*visible_)[term.marker]) AddMarker(term, (*observed_)[term.marker], normal);
}

void DenseIkSolver::AssembleMarkers(Normal* normal) {
  for (int s = static_cast<int>(moments_.size()) - 1; s > 0; --s) {
    const Moments& m = moments_[s];
    Moments& parent = moments_[skeleton_.segments[s].parent];
    parent.weight += m.weight;
    parent.first += m.first;
    parent.second += m.second;
    parent.residual += m.residual;
    parent.residual_moment += m.residual_moment;
  }
  Eigen::MatrixXd& h = normal->jtj;
  h.diagonal().head<3>().array() += moments_[0].weight;
  normal->jtr.head<3>() += moments_[0].residual;
  const Eigen::Vector3d& root = frames_.origin_in_world[0];
  for (int s = 0; s < static_cast<int>(block_.size()); ++s) {
    const int bs = block_[s];
    if (bs < 0) continue;
    const Moments& m = moments_[s];
    const Eigen::Vector3d os = frames_.origin_in_world[s] - root;
    // sum alpha r x (o_s - p) and sum a [o_s - p]_x^T.
    normal->jtr.segment<3>(bs) += m.residual.cross(os) - m.residual_moment;
    h.block<3, 3>(bs, 0) -= Skew(m.weight * os - m.first);
    for (int u = s; u >= 0; u = skeleton_.segments[u].parent) {
      const Eigen::Vector3d ou = frames_.origin_in_world[u] - root;
      // sum a (o_u - p)(o_s - p)^T = W o_u o_s^T - o_u S^T - S o_s^T + M.
      Eigen::Matrix3d outer = m.second;
      outer.noalias() += (m.weight * ou - m.first) * os.transpose();
      outer.noalias() -= ou * m.first.transpose();
      Eigen::Matrix3d block = -outer;
      block.diagonal().array() += outer.trace();
      h.block<3, 3>(bs, block_[u]) += block;
    }
  }
}

void DenseIkSolver::AddRotationTerm(int segment, const Eigen::Vector3d& residual,
                                    const Eigen::Matrix3d& jacobian, bool with_jacobian,
                                    Normal* normal) const {
  if (!with_jacobian) {
    normal->cost += 0.5 * residual.squaredNorm();
    return;
  }
  const int b = block_[segment];
  normal->jtj.block<3, 3>(b, b) += jacobian.transpose() * jacobian;
  normal->jtr.segment<3>(b) += jacobian.transpose() * residual;
}

void DenseIkSolver::AddPriors(const State& state, bool with_jacobian, Normal* normal) const {
  Eigen::Vector3d r;
  Eigen::Matrix3d j;
  Eigen::Matrix3d* jacobian = with_jacobian ? &j : nullptr;
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  for (int s = 0; s < static_cast<int>(block_.size()); ++s) {
    if (block_[s] < 0) continue;
    const Eigen::Matrix3d parent = frames_.ParentRotation(skeleton_, s);
    const Eigen::Quaterniond& q = state.rotations[s];
    if (layout_.rotation_prior_m_per_rad > 0.0) {
      RotationPriorResidual(layout_.rotation_prior_m_per_rad, targets_[s], parent, q, &r, jacobian);
      AddRotationTerm(s, r, j, with_jacobian, normal);
    }
    if (layout_.rest_prior[s] > 0.0) {
      RotationPriorResidual(layout_.rest_prior[s], identity, parent, q, &r, jacobian);
      AddRotationTerm(s, r, j, with_jacobian, normal);
    }
  }
  for (size_t l = 0; l < limit_costs_.size(); ++l) {
    const int s = limit_segments_[l];
    if (JointLimitResidual(limit_costs_[l], frames_.ParentRotation(skeleton_, s),
                           state.rotations[s], &r, jacobian))
      AddRotationTerm(s, r, j, with_jacobian, normal);
  }
}

void DenseIkSolver::EvaluateCost(const State& state, Normal* normal) {
  ComputeChainFrames(skeleton_, state.root_translation, state.rotations, &frames_);
  normal->cost = 0.0;
  normal->marker_sq_sum = 0.0;
  AddMarkers(normal);
  AddPriors(state, false, normal);
}

void DenseIkSolver::Assemble(const State& state, Normal* normal) {
  normal->jtj.setZero();
  normal->jtr.setZero();
  AssembleMarkers(normal);
  AddPriors(state, true, normal);
}

DenseIkSolver::State DenseIkSolver::Step(const State& state, const Eigen::VectorXd& step) const {
  State next = state;
  next.root_translation += step.head<3>();
  for (int s = 0; s < static_cast<int>(block_.size()); ++s)
    if (block_[s] >= 0)
      next.rotations[s] = ApplyWorldRotationStep(frames_.ParentRotation(skeleton_, s),
                                                 step.segment<3>(block_[s]), state.rotations[s]);
  return next;
}

// Ceres's tangent of a quaternion is half the rotation vector (EigenQuaternionManifold).
double DenseIkSolver::StepNorm(const Eigen::VectorXd& step) const {
  return std::sqrt(step.head<3>().squaredNorm() + 0.25 * step.tail(dimension_ - 3).squaredNorm());
}

double DenseIkSolver::GradientMaxNorm(const Eigen::VectorXd& jtr) const {
  const double rotations = dimension_ > 3 ? jtr.tail(dimension_ - 3).cwiseAbs().maxCoeff() : 0.0;
  return std::max(jtr.head<3>().cwiseAbs().maxCoeff(), 2.0 * rotations);
}

DenseIkSolver::Linearization DenseIkSolver::Linearize(const std::vector<Eigen::Vector3d>& observed,
                                                      const std::vector<bool>& visible,
                                                      const SkeletonPose& pose) {
  observed_ = &observed;
  visible_ = &visible;
  targets_ = pose.rotations;
  const State x{pose.root_translation, pose.rotations};
  EvaluateCost(x, &current_);
  Assemble(x, &current_);
  Linearization out;
  out.jtj = current_.jtj.selfadjointView<Eigen::Lower>();
  out.jtr = current_.jtr;
  out.cost = current_.cost;
  return out;
}

DenseIkResult DenseIkSolver::Solve(const std::vector<Eigen::Vector3d>& observed,
                                   const std::vector<bool>& visible, SkeletonPose& pose,
                                   int max_iterations) {
  observed_ = &observed;
  visible_ = &visible;
  targets_ = pose.rotations;
  State x{pose.root_translation, pose.rotations};
  EvaluateCost(x, &current_);
  Assemble(x, &current_);
  DenseIkResult result;
  result.initial_cost = current_.cost;
  const double x_norm = std::sqrt(x.root_translation.squaredNorm() + (dimension_ - 3) / 3.0);
  double radius = kInitialRadius, decrease_factor = 2.0;
  while (result.iterations < max_iterations) {
    if (GradientMaxNorm(current_.jtr) <= options_.gradient_tolerance) {
      result.converged = true;
      break;
    }
    ++result.iterations;
    damped_ = current_.jtj;
    damped_.diagonal() +=
        current_.jtj.diagonal().cwiseMax(kMinDiagonal).cwiseMin(kMaxDiagonal) / radius;
    bool accepted = false;
    if (CholeskyInPlace(damped_)) {
      step_ = -current_.jtr;
      damped_.triangularView<Eigen::Lower>().solveInPlace(step_);
      damped_.triangularView<Eigen::Lower>().transpose().solveInPlace(step_);
      if (StepNorm(step_) <=
          options_.parameter_tolerance * (x_norm + options_.parameter_tolerance)) {
        result.converged = true;
        --result.iterations;  // as Ceres counts: the step that met a tolerance is not an iteration
        break;
      }
      const double model_decrease =
          -(step_.dot(current_.jtr) +
            0.5 * step_.dot(current_.jtj.selfadjointView<Eigen::Lower>() * step_));
      // The step reads x's frames; the candidate's cost replaces them (and x's are recomputed if
      // the step fails). The candidate's J^T J is assembled only once it is accepted.
      const State candidate = Step(x, step_);
      EvaluateCost(candidate, &candidate_);
      const double decrease = current_.cost - candidate_.cost;
      // Ceres's function tolerance: met by the candidate's cost change, accepted or not, and the
      // step that meets it is not taken (nor counted).
      if (std::abs(decrease) <= options_.function_tolerance * current_.cost) {
        result.converged = true;
        --result.iterations;
        break;
      }
      if (model_decrease > 0.0 && decrease / model_decrease > kMinRelativeDecrease) {
        accepted = true;
        const double ratio = decrease / model_decrease;
        radius = std::min(kMaxRadius,
                          radius / std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * ratio - 1.0, 3)));
        decrease_factor = 2.0;
        x = candidate;
        Assemble(x, &candidate_);
        std::swap(current_, candidate_);
      } else {
        // Back to x's frames for the next step.
        ComputeChainFrames(skeleton_, x.root_translation, x.rotations, &frames_);
      }
    }
    if (!accepted) {
      radius /= decrease_factor;
      decrease_factor *= 2.0;
      if (radius < kMinRadius) break;
    }
  }
  result.final_cost = current_.cost;
  result.marker_sq_sum_m2 = current_.marker_sq_sum;
  pose.root_translation = x.root_translation;
  pose.rotations = x.rotations;
  return result;
}

}  // namespace hamilton
