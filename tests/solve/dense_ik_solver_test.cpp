// The dense IK solver (solve/dense_ik_solver.h) against the Ceres IK it replaces: the normal
// equations it assembles (markers through the subtree moments, robust loss, priors, joint limits)
// equal those built from the Ceres cost functions' automatic derivatives, and both solvers stop
// at the same pose.
#include "solve/dense_ik_solver.h"

#include <memory>
#include <random>
#include <vector>

#include <ceres/loss_function.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>

#include "solve/marker_cost.h"
#include "tests/solve/solve_testing.h"
#include "tests/solve/tangent_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

using testing::ToWorldTangent;

struct Frame {
  Skeleton skeleton = testing::TestSkeleton();
  SkeletonPose truth, start;
  std::vector<Eigen::Vector3d> observed;
  std::vector<bool> visible;
};

// A random pose observed with 1 mm noise, one marker missing and one 5 cm off (beyond the Huber
// scale), and a warm start a few degrees away.
Frame MakeFrame(unsigned seed) {
  Frame f;
  std::mt19937 rng(seed);
  f.truth = testing::RandomPose(f.skeleton, rng);
  f.observed = testing::Observe(f.skeleton, f.truth, rng, 0.001);
  f.visible.assign(f.observed.size(), true);
  f.visible[4] = false;
  f.observed[4] = Eigen::Vector3d::Constant(NAN);
  f.observed[10] += Eigen::Vector3d(0.05, 0.0, 0.0);
  f.start = f.truth;
  f.start.root_translation += Eigen::Vector3d(0.01, -0.02, 0.005);
  for (Eigen::Quaterniond& q : f.start.rotations)
    q = (q * testing::RandomRotation(rng, 5.0 * kDeg)).normalized();
  return f;
}

// With `cone`, a swing-twist limit on the left hip too.
IkOptions Options(const Skeleton& skeleton, bool cone = false) {
  IkOptions options;
  IkJointLimit elbow;  // tight enough to be broken by the random pose
  elbow.segment = *skeleton.FindSegment("forearm_l");
  elbow.min_rad = Eigen::Vector3d(-5.0, -5.0, -5.0) * kDeg;
  elbow.max_rad = Eigen::Vector3d(5.0, 5.0, 5.0) * kDeg;
  IkJointLimit hip;  // a swing-twist limit as tight
  hip.kind = IkJointLimit::Kind::kSwingTwist;
  hip.segment = *skeleton.FindSegment("thigh_l");
  hip.swing_max_rad = 5.0 * kDeg;
  hip.twist_min_rad = -5.0 * kDeg;
  hip.twist_max_rad = 5.0 * kDeg;
  options.joint_limits = {elbow};
  if (cone) options.joint_limits.push_back(hip);
  return options;
}

DenseIkLayout Layout(const Skeleton& skeleton, const IkOptions& options) {
  DenseIkLayout layout;
  layout.driven.assign(skeleton.segments.size(), true);
  layout.driven[*skeleton.FindSegment("hand_r_fingers")] = false;  // no marker below
  layout.rest_prior.assign(skeleton.segments.size(), 0.0);
  layout.rest_prior[*skeleton.FindSegment("head")] = options.rest_prior_m_per_rad;
  layout.rest_prior[*skeleton.FindSegment("head_top")] = options.rest_prior_m_per_rad;
  layout.rotation_prior_m_per_rad = options.rotation_prior_m_per_rad;
  return layout;
}

// The same normal equations from Ceres's cost functions: rows of J (world tangent, loss-corrected
// by sqrt(rho') as Ceres's corrector does when rho'' <= 0) and the residuals, accumulated.
struct Reference {
  Eigen::MatrixXd jtj;
  Eigen::VectorXd jtr;
  double cost = 0.0;
};

void AddQuaternionTerm(const ceres::CostFunction& cost, int segment, const std::vector<int>& column,
                       const Frame& f, const ChainFrames& frames, Reference* out) {
  const testing::QuaternionCostValue value =
      testing::EvaluateQuaternionCost(cost, f.start.rotations[segment]);
  const Eigen::Vector3d& r = value.residual;
  const Eigen::MatrixXd j = ToWorldTangent(value.ambient, f.start.rotations[segment],
                                           frames.ParentRotation(f.skeleton, segment));
  const int c = column[segment];
  out->jtj.block<3, 3>(c, c) += j.transpose() * j;
  out->jtr.segment<3>(c) += j.transpose() * r;
  out->cost += 0.5 * r.squaredNorm();
}

void AddMarkerTerm(int m, const std::vector<int>& column, const Frame& f, const IkOptions& options,
                   const ChainFrames& frames, Reference* out) {
  const testing::MarkerCostValue value =
      testing::EvaluateMarkerCost(f.skeleton, m, f.observed[m], f.start);
  const std::vector<int>& chain = value.chain;
  const Eigen::Vector3d& r = value.residual;
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(3, out->jtr.size());
  j.leftCols<3>() = value.translation;
  for (size_t i = 0; i < chain.size(); ++i)
    j.middleCols<3>(column[chain[i]]) =
        ToWorldTangent(value.rotations[i], f.start.rotations[chain[i]],
                       frames.ParentRotation(f.skeleton, chain[i]));
  double rho[3];
  ceres::HuberLoss(options.loss_scale_m).Evaluate(r.squaredNorm(), rho);
  out->jtj += rho[1] * j.transpose() * j;
  out->jtr += rho[1] * j.transpose() * r;
  out->cost += 0.5 * rho[0];
}

Reference CeresNormalEquations(const Frame& f, const IkOptions& options,
                               const DenseIkLayout& layout) {
  std::vector<int> column(f.skeleton.segments.size(), -1);
  int n = 3;
  for (size_t s = 0; s < column.size(); ++s)
    if (layout.driven[s]) column[s] = std::exchange(n, n + 3);
  Reference out{Eigen::MatrixXd::Zero(n, n), Eigen::VectorXd::Zero(n), 0.0};
  ChainFrames frames;
  ComputeChainFrames(f.skeleton, f.start.root_translation, f.start.rotations, &frames);
  for (int m = 0; m < static_cast<int>(f.skeleton.markers.size()); ++m)
    if (f.visible[m]) AddMarkerTerm(m, column, f, options, frames, &out);
  const double identity[4] = {0.0, 0.0, 0.0, 1.0};
  for (int s = 0; s < static_cast<int>(column.size()); ++s) {
    if (!layout.driven[s]) continue;
    const Eigen::Vector4d target = f.start.rotations[s].coeffs();
    AddQuaternionTerm(*RotationPriorCost::Create(layout.rotation_prior_m_per_rad, target.data()), s,
                      column, f, frames, &out);
    if (layout.rest_prior[s] > 0.0)
      AddQuaternionTerm(*RotationPriorCost::Create(layout.rest_prior[s], identity), s, column, f,
                        frames, &out);
  }
  for (const IkJointLimit& limit : options.joint_limits)
    AddQuaternionTerm(*JointLimitCost::Create(options.joint_limit_m_per_rad, limit), limit.segment,
                      column, f, frames, &out);
  return out;
}

TEST(DenseIkSolver, NormalEquationsMatchTheCeresCostFunctions) {
  for (const unsigned seed : {31u, 32u, 33u}) {
    const Frame f = MakeFrame(seed);
    const IkOptions options = Options(f.skeleton, /*cone=*/true);
    const DenseIkLayout layout = Layout(f.skeleton, options);
    DenseIkSolver solver(f.skeleton, options, layout);
    const DenseIkSolver::Linearization ours = solver.Linearize(f.observed, f.visible, f.start);
    const Reference theirs = CeresNormalEquations(f, options, layout);
    ASSERT_EQ(ours.jtj.rows(), theirs.jtj.rows());
    const double scale = theirs.jtj.cwiseAbs().maxCoeff();
    EXPECT_MATRIX_NEAR(ours.jtj, theirs.jtj, 1e-12 * scale);
    EXPECT_MATRIX_NEAR(ours.jtr, theirs.jtr, 1e-12 * std::max(1.0, theirs.jtr.norm()));
    EXPECT_NEAR(ours.cost, theirs.cost, 1e-12 * theirs.cost);
  }
}

// No function tolerance and a step tolerance at rounding, so that both run to the minimum (the
// weak directions, which only the 3 mm/rad rest prior holds, converge linearly): the poses agree
// far below any accuracy that matters (the frame's noise is 1 mm, ~0.5 degrees over a 10 cm
// lever).
TEST(DenseIkSolver, StopsWhereTheCeresSolverStops) {
  for (const unsigned seed : {41u, 42u, 43u}) {
    const Frame f = MakeFrame(seed);
    IkOptions options = Options(f.skeleton);
    options.function_tolerance = 0.0;
    options.parameter_tolerance = 1e-15;
    options.max_iterations = 200;
    SkeletonPose dense_pose = f.start, ceres_pose = f.start;
    IkProblem dense(f.skeleton, options);
    const IkFrameSummary a = dense.Solve(f.observed, dense_pose);
    options.solver = IkSolver::kCeres;
    IkProblem ceres(f.skeleton, options);
    const IkFrameSummary b = ceres.Solve(f.observed, ceres_pose);
    ASSERT_TRUE(a.solved && b.solved);
    EXPECT_NEAR(a.initial_cost, b.initial_cost, 1e-12 * b.initial_cost);
    EXPECT_NEAR(a.final_cost, b.final_cost, 1e-9 * b.final_cost);
    EXPECT_NEAR(a.marker_rmse_m, b.marker_rmse_m, 1e-9);
    EXPECT_LT((dense_pose.root_translation - ceres_pose.root_translation).norm(), 1e-8);
    for (size_t s = 0; s < f.skeleton.segments.size(); ++s)
      EXPECT_LT(testing::AngleBetween(dense_pose.rotations[s], ceres_pose.rotations[s]),
                1e-6 * kDeg)
          << f.skeleton.segments[s].name;
  }
}

// With a swing-twist limit broken at the solution too, both reach the same cost (its flat
// directions then leave the poses apart by up to 1e-7 rad, above the test above's bound: not
// asserted).
TEST(DenseIkSolver, ReachesTheCeresSolversCostWithASwingTwistLimit) {
  for (const unsigned seed : {41u, 42u, 43u}) {
    const Frame f = MakeFrame(seed);
    IkOptions options = Options(f.skeleton, /*cone=*/true);
    options.function_tolerance = 0.0;
    options.parameter_tolerance = 1e-15;
    options.max_iterations = 200;
    SkeletonPose dense_pose = f.start, ceres_pose = f.start;
    const IkFrameSummary a = IkProblem(f.skeleton, options).Solve(f.observed, dense_pose);
    options.solver = IkSolver::kCeres;
    const IkFrameSummary b = IkProblem(f.skeleton, options).Solve(f.observed, ceres_pose);
    ASSERT_TRUE(a.solved && b.solved);
    EXPECT_TRUE(a.converged && b.converged);
    EXPECT_NEAR(a.initial_cost, b.initial_cost, 1e-12 * b.initial_cost);
    EXPECT_NEAR(a.final_cost, b.final_cost, 1e-9 * b.final_cost);
    EXPECT_NEAR(a.marker_rmse_m, b.marker_rmse_m, 1e-9);
  }
}

TEST(DenseIkSolver, RejectsALayoutOfTheWrongSize) {
  const Skeleton skeleton = testing::TestSkeleton();
  DenseIkLayout layout;
  EXPECT_THROW(DenseIkSolver(skeleton, IkOptions(), layout), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
