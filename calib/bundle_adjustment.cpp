#include "calib/bundle_adjustment.h"

#include <array>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>

#include "calib/ceres_helpers.h"
#include "calib/reprojection_error.h"
#include "core/error.h"

namespace hamilton {

namespace {

using PoseBlock = std::array<double, kPoseBlockSize>;

void CheckIndices(const std::vector<BoardObservations>& observations,
                  const BundleAdjustmentState& state) {
  const int num_cameras = static_cast<int>(state.cameras.size());
  const int num_boards = static_cast<int>(state.world_from_board.size());
  for (const BoardObservations& o : observations) {
    CheckArgument(o.camera >= 0 && o.camera < num_cameras,
                  "BundleAdjust: camera index out of range");
    CheckArgument(o.board >= 0 && o.board < num_boards, "BundleAdjust: board index out of range");
    CheckArgument(o.points_in_board.size() == o.pixels.size(),
                  "BundleAdjust: points and pixels differ in number");
  }
  CheckArgument(
      state.board_fixed.empty() || static_cast<int>(state.board_fixed.size()) == num_boards,
      "BundleAdjust: board_fixed must be empty or have one flag per board pose");
  CheckArgument(state.fixed_camera >= -1 && state.fixed_camera < num_cameras,
                "BundleAdjust: fixed_camera out of range");
}

}  // namespace

std::string BundleAdjustmentOptions::Check() const {
  if (!(huber_px >= 0.0)) return "BundleAdjustmentOptions: huber_px must not be negative";
  if (max_iterations < 1) return "BundleAdjustmentOptions: max_iterations must be at least 1";
  if (!(function_tolerance > 0.0 && gradient_tolerance > 0.0 && parameter_tolerance > 0.0))
    return "BundleAdjustmentOptions: tolerances must be positive";
  if (num_threads < 1) return "BundleAdjustmentOptions: num_threads must be at least 1";
  return "";
}

BundleAdjustmentSummary BundleAdjust(const std::vector<BoardObservations>& observations,
                                     const BundleAdjustmentOptions& options,
                                     BundleAdjustmentState* state) {
  const std::string problem_text = options.Check();
  CheckArgument(problem_text.empty(), problem_text);
  CheckIndices(observations, *state);

  const size_t num_cameras = state->cameras.size();
  const size_t num_boards = state->world_from_board.size();
  // Ceres works on copies: `state` changes only when the solution is usable.
  std::vector<std::array<double, kNumIntrinsics>> intrinsic_blocks(num_cameras);
  std::vector<PoseBlock> cam_blocks(num_cameras), board_blocks(num_boards);
  for (size_t c = 0; c < num_cameras; ++c) {
    intrinsic_blocks[c] = state->cameras[c].intrinsics;
    cam_blocks[c] = PoseBlockFromRigid(state->cameras[c].cam_from_world);
  }
  for (size_t b = 0; b < num_boards; ++b)
    board_blocks[b] = PoseBlockFromRigid(state->world_from_board[b]);

  ceres::Problem problem;
  ceres::LossFunction* loss =
      options.huber_px > 0.0 ? new ceres::HuberLoss(options.huber_px) : nullptr;
  std::vector<bool> camera_used(num_cameras, false), board_used(num_boards, false);
  for (const BoardObservations& o : observations) {
    double* intrinsics = intrinsic_blocks[o.camera].data();
    for (size_t i = 0; i < o.pixels.size(); ++i) {
      problem.AddResidualBlock(
          BoardCornerReprojectionError::Create(o.points_in_board[i], o.pixels[i]), loss, intrinsics,
          cam_blocks[o.camera].data(), board_blocks[o.board].data());
    }
    camera_used[o.camera] = camera_used[o.camera] || !o.pixels.empty();
    board_used[o.board] = board_used[o.board] || !o.pixels.empty();
  }

  // Problem takes ownership of the manifolds; one instance serves every pose block.
  PoseManifold* pose_manifold = new PoseManifold();
  bool manifold_used = false;
  ceres::ParameterBlockOrdering* ordering = new ceres::ParameterBlockOrdering;
  for (size_t c = 0; c < num_cameras; ++c) {
    if (!camera_used[c]) continue;
    ConfigureIntrinsics(&problem, intrinsic_blocks[c].data(), state->cameras[c].num_distortion,
                        options.refine_intrinsics);
    problem.SetManifold(cam_blocks[c].data(), pose_manifold);
    manifold_used = true;
    if (static_cast<int>(c) == state->fixed_camera)
      problem.SetParameterBlockConstant(cam_blocks[c].data());
    ordering->AddElementToGroup(intrinsic_blocks[c].data(), 1);
    ordering->AddElementToGroup(cam_blocks[c].data(), 1);
  }
  for (size_t b = 0; b < num_boards; ++b) {
    if (!board_used[b]) continue;
    problem.SetManifold(board_blocks[b].data(), pose_manifold);
    manifold_used = true;
    if (!state->board_fixed.empty() && state->board_fixed[b])
      problem.SetParameterBlockConstant(board_blocks[b].data());
    ordering->AddElementToGroup(board_blocks[b].data(), 0);
  }
  if (!manifold_used) delete pose_manifold;

  BundleAdjustmentSummary result;
  if (problem.NumResidualBlocks() == 0) {
    delete ordering;
    result.termination = "NO_RESIDUALS";
    result.message = "no observations";
    return result;
  }

  result = SolveBundleAdjustment(options, ordering, &problem);
  if (!result.usable) return result;

  for (size_t c = 0; c < num_cameras; ++c) {
    state->cameras[c].intrinsics = intrinsic_blocks[c];
    state->cameras[c].cam_from_world = RigidFromPoseBlock(cam_blocks[c]);
  }
  for (size_t b = 0; b < num_boards; ++b)
    state->world_from_board[b] = RigidFromPoseBlock(board_blocks[b]);
  return result;
}

std::vector<std::vector<double>> ReprojectionErrors(
    const std::vector<BoardObservations>& observations, const BundleAdjustmentState& state) {
  std::vector<std::vector<double>> errors;
  errors.reserve(observations.size());
  for (const BoardObservations& o : observations) {
    const Camera& camera = state.cameras.at(o.camera);
    const Rigid3d& world_from_board = state.world_from_board.at(o.board);
    std::vector<double>& e = errors.emplace_back();
    e.reserve(o.pixels.size());
    for (size_t i = 0; i < o.pixels.size(); ++i) {
      const std::optional<Eigen::Vector2d> pixel =
          camera.Project(world_from_board * o.points_in_board[i]);
      e.push_back(pixel ? (*pixel - o.pixels[i]).norm() : std::numeric_limits<double>::infinity());
    }
  }
  return errors;
}

}  // namespace hamilton
