#pragma once
// A hand-written Levenberg-Marquardt on the dense normal equations of one IK frame, with the
// analytic Jacobians of the kinematic chain (solve/chain_jacobian.h): IkProblem's default solver
// (IkSolver::kDense, solve/ik_problem.h), which keeps the Ceres solver as the reference.
//
// Why not Ceres: the problem is small and dense (3 + 3 x driven segments tangent dimensions, at
// most ~70; every marker depends on the root), so the factorisation itself takes microseconds,
// and a Ceres solve of it spends most of its time elsewhere (residual-block bookkeeping,
// program evaluation, autodiff of each marker's chain, the trust-region machinery). Here one
// forward-kinematics pass gives every marker's Jacobian as one skew matrix per ancestor, J^T J
// is accumulated 3x3 block by block, and the step is one dense Cholesky factorisation.
//
// The cost is the one IkProblem hands to Ceres, term for term: 1/2 sum rho(|w (p - y)|^2) over the
// visible markers (rho the robust loss, applied as Ceres does: residual and Jacobian scaled by
// sqrt(rho'), which for Huber and Cauchy is Ceres's corrector as rho'' <= 0), plus 1/2 |r|^2 of
// the rotation priors and the joint limits. The iteration is Ceres's Levenberg-Marquardt: the
// damping D / radius with D = diag(J^T J) (clamped to [1e-6, 1e32]), the same radius update and
// step acceptance, and the same three convergence tests (IkOptions' tolerances; step and gradient
// measured in Ceres's tangent units, half the rotation angle), so both stop at the same minimum to
// within those tolerances.

#include <vector>

#include <Eigen/Core>

#include "core/skeleton.h"
#include "solve/chain_jacobian.h"
#include "solve/ik_problem.h"
#include "solve/joint_limit_cost.h"

namespace hamilton {

// What the dense solver estimates and which priors hold it, fixed for a skeleton (IkProblem
// builds it once).
struct DenseIkLayout {
  std::vector<bool> driven;               // per segment: its rotation is estimated
  std::vector<double> rest_prior;         // per segment: stiffness toward the identity, 0 for none
  double rotation_prior_m_per_rad = 0.0;  // toward the warm start, on every driven segment
};

struct DenseIkResult {
  // Steps tried (accepted and not), counted as Ceres counts them: the step that meets the function
  // or parameter tolerance is not an iteration.
  int iterations = 0;
  bool converged = false;
  double initial_cost = 0.0;  // 1/2 sum rho(|r|^2), m^2, as Ceres's
  double final_cost = 0.0;
  double marker_sq_sum_m2 = 0.0;  // sum of |p - y|^2 over the visible markers at the solution
};

class DenseIkSolver {
 public:
  // Throws std::invalid_argument when the layout does not fit the skeleton. The skeleton must
  // outlive the solver.
  DenseIkSolver(const Skeleton& skeleton, const IkOptions& options, DenseIkLayout layout);

  // `observed[m]` as IkProblem::Solve's, `visible[m]` whether marker m takes part. `pose` holds
  // unit quaternions: the warm start and the prior target on input, the solution on output.
  DenseIkResult Solve(const std::vector<Eigen::Vector3d>& observed,
                      const std::vector<bool>& visible, SkeletonPose& pose, int max_iterations);

  // The linearisation every step starts from, at `pose` with its rotations as the prior targets:
  // J^T J (both triangles), J^T r and the cost, with J in the tangent space of
  // solve/chain_jacobian.h, columns [t, w_s for each driven segment s in skeleton order].
  struct Linearization {
    Eigen::MatrixXd jtj;
    Eigen::VectorXd jtr;
    double cost = 0.0;
  };
  Linearization Linearize(const std::vector<Eigen::Vector3d>& observed,
                          const std::vector<bool>& visible, const SkeletonPose& pose);

 private:
  // Sums over the visible markers on a segment (then: on its subtree) with a = w^2 rho', points x
  // relative to the root's origin: sum a, sum a x, sum a x x^T, sum alpha r, sum alpha r x x
  // (alpha r the loss-corrected weighted residual, solve/dense_ik_solver.cpp).
  struct Moments {
    double weight = 0.0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    Eigen::Vector3d residual = Eigen::Vector3d::Zero();
    Eigen::Vector3d residual_moment = Eigen::Vector3d::Zero();
  };
  struct MarkerTerm {
    int marker = 0;
    int segment = 0;
    double weight = 1.0;
  };
  struct State {
    Eigen::Vector3d root_translation;
    std::vector<Eigen::Quaterniond> rotations;
  };
  struct Normal {  // lower triangle of J^T J and J^T r at a state, and the cost there
    Eigen::MatrixXd jtj;
    Eigen::VectorXd jtr;
    double cost = 0.0;
    double marker_sq_sum = 0.0;
  };

  // The cost at `state` (and frames_ and the markers' moments there); then J^T J and J^T r.
  void EvaluateCost(const State& state, Normal* normal);
  void Assemble(const State& state, Normal* normal);
  void AddMarkers(Normal* normal);
  void AddMarker(const MarkerTerm& term, const Eigen::Vector3d& observed, Normal* normal);
  void AssembleMarkers(Normal* normal);
  // The priors and joint limits: their cost, or (with_jacobian) only their J^T J and J^T r.
  void AddPriors(const State& state, bool with_jacobian, Normal* normal) const;
  void AddRotationTerm(int segment, const Eigen::Vector3d& residual,
                       const Eigen::Matrix3d& jacobian, bool with_jacobian, Normal* normal) const;
  State Step(const State& state, const Eigen::VectorXd& step) const;
  // |step| in Ceres's tangent units and |x| as Ceres measures its parameter vector.
  double StepNorm(const Eigen::VectorXd& step) const;
  double GradientMaxNorm(const Eigen::VectorXd& jtr) const;

  const Skeleton& skeleton_;
  const IkOptions options_;
  const DenseIkLayout layout_;
  std::vector<int> block_;  // per segment: first column of its rotation step, -1 if not driven
  int dimension_ = 3;
  std::vector<MarkerTerm> markers_;
  std::vector<JointLimitCost> limit_costs_;
  std::vector<int> limit_segments_;
  // Per-frame data and workspace, kept across frames so that a frame allocates nothing.
  const std::vector<Eigen::Vector3d>* observed_ = nullptr;
  const std::vector<bool>* visible_ = nullptr;
  std::vector<Eigen::Quaterniond> targets_;
  ChainFrames frames_;
  std::vector<Moments> moments_;  // per segment
  Normal current_, candidate_;
  Eigen::MatrixXd damped_;
  Eigen::VectorXd step_;
};

}  // namespace hamilton
