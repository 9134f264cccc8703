#pragma once
// Per-frame inverse kinematics: the skeleton pose (root translation and one unit quaternion per
// segment) whose markers best match the observed marker positions of one frame, in the weighted,
// robust least-squares sense, solved by Levenberg-Marquardt: by default the dense solver with
// analytic Jacobians (solve/dense_ik_solver.h, docs/ik_solver.md), or Ceres (quaternions on
// ceres::EigenQuaternionManifold, autodiff costs of solve/marker_cost.h), the reference that the
// dense solver is tested against. Both minimise the same cost with the same tolerances.
//
// IkProblem is the reusable workspace (Pinocchio's model/data split): it is built once per skeleton
// and holds the dense solver's layout and buffers, or one persistent ceres::Problem; each frame
// only leaves missing markers out, updates the observations and the rotation priors, and solves
// from the warm start it is given.
//
// What holds the rotations the markers do not determine:
//  - A segment whose subtree carries no marker (toes or fingers without markers) does not enter the
//    problem at all: its rotation is left as given, i.e. held at the previous frame's value, which
//    is the rest pose (identity) from the first frame on. This is the limit of an infinitely stiff
//    prior toward the previous frame.
//  - Every other segment has a prior toward its warm-start rotation (RotationPriorCost,
//    IkOptions::rotation_prior_m_per_rad). SolveTake's warm start is the constant-velocity
//    prediction from the two previous frames, so this is a temporal regulariser: rotations the
//    markers leave undetermined (the twist of a segment whose markers are collinear with its
//    joint, the split of a rotation between a marker-less segment and its child) or weakly
//    determined (a clavicle with one marker) do not jump with the marker noise, and the normal
//    equations stay well conditioned. Its bias on a rotation the markers determine is about
//    s^2 / (s^2 + n L^2) of the prediction error (n markers at lever arm L): ~3 % for the default
//    s = 30 mm/rad and 3 markers at 10 cm, of a prediction error of a frame's acceleration
//    (0.05 degrees for walking at 240 Hz).
//  - Segments with fewer than 3 markers of their own, and the children of such segments (which
//    share the undetermined directions), also have a weaker prior toward the rest pose
//    (IkOptions::rest_prior_m_per_rad): without it the undetermined directions have no restoring
//    force and random-walk under marker noise; with it they settle on the smallest rotations that
//    fit the markers (e.g. an even split of the trunk's bend over the marker-less spine segments
//    and the thorax). Its bias on a rotation the markers determine is about s^2 / (s^2 + n L^2)
//    of the joint angle: 0.3 % for s = 3 mm/rad and 3 markers at 3 cm, 0.03 % at 10 cm. Other
//    segments, and the root, get none. (Putting it on every joint measured the same within
//    0.01 degrees on the small preset, with bias on the well-determined ones.)

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton.h"
#include "solve/joint_limit_cost.h"

namespace ceres {
class CostFunction;
class LossFunction;
class Manifold;
class Problem;
namespace internal {
class ResidualBlock;
}  // namespace internal
}  // namespace ceres

namespace hamilton {

class DenseIkSolver;

// How IkProblem solves a frame. Both minimise the same cost from the same start with the same
// tolerances; they differ in speed (bench/ik_bench.cpp).
enum class IkSolver {
  kDense,  // Levenberg-Marquardt on the dense normal equations with analytic Jacobians
           // (solve/dense_ik_solver.h)
  kCeres,  // Ceres (autodiff marker costs, solve/marker_cost.h): the reference
};

enum class IkLoss {
  kTrivial,  // plain least squares
  kHuber,    // quadratic up to the scale, linear beyond
  kCauchy,   // log(1 + (r/scale)^2): stronger down-weighting of gross errors (mislabels)
};

struct IkOptions {
  IkSolver solver = IkSolver::kDense;
  IkLoss loss = IkLoss::kHuber;
  // Scale of the robust loss on the weighted marker residual, metres. Residuals well below it are
  // plain least squares.
  double loss_scale_m = 0.015;
  // Stiffness of the prior toward the warm-start rotation, metres of marker error per radian
  // (see above; 0.03 m/rad: one degree weighs like 0.5 mm of marker error). Measured on the small
  // synthetic preset (seed 7, rest prior 3 mm/rad), joint-angle RMSE in degrees with 0.5 mm marker
  // noise / without noise: 1.11 / 0.37 at 1 mm/rad, 1.03 / 0.37 at 10, 0.90 / 0.38 at 30,
  // 0.70 / 0.43 at 100; at 100 the bias is a quarter of the prediction error on well-determined
  // joints, too much for faster motions. 0 disables it.
  double rotation_prior_m_per_rad = 0.03;
  // Stiffness of the prior toward the rest pose (identity), metres per radian, on the non-root
  // segments with fewer than 3 markers of their own and their children (see above). Where the
  // markers leave a direction undetermined, the prior toward the previous frame alone gives it no
  // restoring force, so marker noise makes it random-walk (the split of a rotation among
  // marker-less spine segments drifted by 180 degrees in 2 s with 0.5 mm noise); this one pulls
  // such directions toward the smallest rotation. 0 disables it.
  double rest_prior_m_per_rad = 3e-3;
  // Levenberg-Marquardt iterations per frame (warm-started frames converge in a few).
  int max_iterations = 50;
  // Ceres's convergence tolerances: relative cost change, max-norm of the projected gradient
  // (m^2 per radian or metre), relative step size (the parameter vector's norm is a few units, so
  // 1e-8 stops at steps of a few 1e-8 rad, i.e. ~1e-6 degrees). Where the markers leave a direction
  // to the weak prior alone, Gauss-Newton converges only linearly along it; these values stop
  // there once the remaining change is far below any accuracy that matters.
  double function_tolerance = 1e-8;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-8;
  // Frames with fewer visible, matched markers are not solved: the pose is kept as given.
  int min_visible_markers = 3;
  // Joint limits as soft costs (solve/joint_limit_cost.h), at most one per segment, on the
  // segments the problem estimates; empty for none. The skeleton's (IK mode fills them from the
  // model file, solve/cgm1_ik.h).
  std::vector<IkJointLimit> joint_limits;
  // Their stiffness, metres of marker error per radian beyond a limit (1 m/rad: a degree beyond
  // weighs like 17 mm of marker error, so a limit gives way only to markers that clearly demand
  // it).
  double joint_limit_m_per_rad = 1.0;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct IkFrameSummary {
  bool solved = false;  // false: fewer than min_visible_markers markers; pose left unchanged
  int visible_markers = 0;
  int iterations = 0;         // Levenberg-Marquardt iterations (successful and not)
  bool converged = false;     // Ceres reported convergence (not the iteration limit)
  double initial_cost = 0.0;  // Ceres's cost, 1/2 sum of rho(|r|^2) over all residuals, m^2
  double final_cost = 0.0;
  // RMS distance between the solved and the observed markers (unweighted, visible markers only),
  // metres.
  double marker_rmse_m = 0.0;
};

class IkProblem {
 public:
  // Throws std::invalid_argument when the options or the skeleton are invalid. The skeleton must
  // outlive the problem.
  IkProblem(const Skeleton& skeleton, const IkOptions& options);
  ~IkProblem();
  IkProblem(const IkProblem&) = delete;
  IkProblem& operator=(const IkProblem&) = delete;

  // Solves one frame. `observed_in_world[m]` is the world position (metres) of
  // skeleton.markers[m], non-finite when the marker is missing. `pose` is the warm start (and the
  // prior target) on input and the solution on output; its quaternions need not be normalised.
  // `max_iterations` < 0 uses IkOptions::max_iterations.
  IkFrameSummary Solve(const std::vector<Eigen::Vector3d>& observed_in_world, SkeletonPose& pose,
                       int max_iterations = -1);

  // True for segments whose subtree carries at least one marker with a positive weight: the ones
  // whose rotation the problem estimates.
  const std::vector<bool>& driven_segments() const { return driven_; }

 private:
  void BuildCeresProblem(const std::vector<bool>& rest_prior);
  void SetActive(int marker, bool active);
  // Ceres's solve of the frame set up in the parameter blocks; fills the summary's solver fields.
  void SolveWithCeres(int max_iterations, IkFrameSummary* summary);

  const Skeleton& skeleton_;
  const IkOptions options_;
  std::vector<bool> driven_;
  std::vector<bool> visible_;             // per marker, this frame
  std::unique_ptr<DenseIkSolver> dense_;  // IkSolver::kDense
  // IkSolver::kCeres: parameter blocks and the data the functors read.
  double root_translation_[3] = {0.0, 0.0, 0.0};
  std::vector<double> rotations_;                    // 4 per segment, x y z w
  std::vector<double> prior_targets_;                // 4 per segment, x y z w
  const double identity_[4] = {0.0, 0.0, 0.0, 1.0};  // the rest prior's target
  std::vector<double> observed_;                     // 3 per marker, metres
  // Residual blocks, owned here so that markers can leave and re-enter the problem.
  std::vector<std::unique_ptr<ceres::CostFunction>> marker_costs_;
  std::vector<std::vector<double*>> marker_blocks_;
  std::vector<ceres::internal::ResidualBlock*> marker_residuals_;  // nullptr while inactive
  std::vector<std::unique_ptr<ceres::CostFunction>> prior_costs_;
  std::unique_ptr<ceres::LossFunction> loss_;
  std::unique_ptr<ceres::Manifold> quaternion_manifold_;
  std::unique_ptr<ceres::Problem> problem_;
};

}  // namespace hamilton
