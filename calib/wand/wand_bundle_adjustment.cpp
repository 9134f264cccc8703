#include "calib/wand/wand_bundle_adjustment.h"

#include <array>
#include <limits>

#include <ceres/ceres.h>

#include "calib/ceres_helpers.h"
#include "calib/reprojection_error.h"
#include "calib/wand/wand_reprojection_error.h"
#include "core/error.h"

namespace hamilton {

namespace {

using WandManifold = ceres::ProductManifold<ceres::EuclideanManifold<3>, ceres::SphereManifold<3>>;
using WandBlock = std::array<double, kWandBlockSize>;

void CheckIndices(const std::vector<WandObservation>& observations,
                  const std::vector<ControlPointObservation>& controls, size_t num_markers,
                  const WandAdjustmentState& state) {
  const int num_cameras = static_cast<int>(state.cameras.size());
  const int num_wands = static_cast<int>(state.wands.size());
  for (const WandObservation& o : observations) {
    CheckArgument(o.camera >= 0 && o.camera < num_cameras,
                  "WandBundleAdjust: camera index out of range");
    CheckArgument(o.wand >= 0 && o.wand < num_wands, "WandBundleAdjust: wand index out of range");
    CheckArgument(o.marker >= 0 && o.marker < static_cast<int>(num_markers),
                  "WandBundleAdjust: marker index out of range");
  }
  for (const ControlPointObservation& o : controls)
    CheckArgument(o.camera >= 0 && o.camera < num_cameras && o.frames >= 1,
                  "WandBundleAdjust: control point camera out of range or no frames");
  CheckArgument(
      state.fixed_camera >= (controls.empty() ? 0 : -1) && state.fixed_camera < num_cameras,
      "WandBundleAdjust: fixed_camera out of range (-1 only with control points)");
}

// The control points' residuals: board-corner residuals (calib/reprojection_error.h) of a world
// point on an L-frame held at the identity (its layout is the world), the cost scaled by the
// centroids each averages. `world_from_lframe` must outlive the solve.
void AddControlPoints(const std::vector<ControlPointObservation>& controls,
                      std::vector<std::array<double, kNumIntrinsics>>* intrinsics,
                      std::vector<std::array<double, kPoseBlockSize>>* poses,
                      std::array<double, kPoseBlockSize>* world_from_lframe,
                      std::vector<bool>* camera_used, ceres::Problem* problem) {
  if (controls.empty()) return;
  *world_from_lframe = PoseBlockFromRigid(Rigid3d());
  for (const ControlPointObservation& o : controls) {
    problem->AddResidualBlock(
        BoardCornerReprojectionError::Create(o.point_in_world, o.pixel),
        new ceres::ScaledLoss(nullptr, static_cast<double>(o.frames), ceres::TAKE_OWNERSHIP),
        (*intrinsics)[o.camera].data(), (*poses)[o.camera].data(), world_from_lframe->data());
    (*camera_used)[o.camera] = true;
  }
  problem->SetParameterBlockConstant(world_from_lframe->data());
}

// The scale gauge of a one-marker wand (nothing in the residuals fixes it): the distance of one
// camera's centre from the fixed camera's, held at its start (|t| of cam_from_world is that
// distance when the fixed camera sits at the origin of the world, as the first poses put it; any
// other world keeps the residual a pure gauge condition all the same). Pixels per metre of
// change: stiff against the reprojection residuals, which do not resist it.
class ScaleGaugeError {
 public:
  explicit ScaleGaugeError(double distance) : distance_(distance) {}
  template <typename T>
  bool operator()(const T* cam_from_world, T* residual) const {
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t(cam_from_world + 4);
    residual[0] = T(kWeight) * (t.norm() - T(distance_));
    return true;
  }
  static constexpr double kWeight = 1e4;

 private:
  const double distance_;
};

// A one-marker wand's free points leave the intrinsics a projective ambiguity to trade against;
// the pixels' aspect ratio, held at its start (fy / fx), removes it (with zero skew, per camera).
class AspectError {
 public:
  explicit AspectError(double ratio) : ratio_(ratio) {}
  template <typename T>
  bool operator()(const T* intrinsics, T* residual) const {
    residual[0] = T(kWeight) * (intrinsics[1] - T(ratio_) * intrinsics[0]);
    return true;
  }
  static constexpr double kWeight = 100.0;

 private:
  const double ratio_;
};

// Adds the scale gauge on the first used camera other than the fixed one.
void AddScaleGauge(const std::vector<bool>& camera_used, int fixed_camera,
                   std::vector<std::array<double, kPoseBlockSize>>* poses,
                   ceres::Problem* problem) {
  for (size_t c = 0; c < camera_used.size(); ++c) {
    if (!camera_used[c] || static_cast<int>(c) == fixed_camera) continue;
    double* pose = (*poses)[c].data();
    const double distance = Eigen::Map<const Eigen::Vector3d>(pose + 4).norm();
    if (!(distance > 0.0)) continue;
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<ScaleGaugeError, 1, kPoseBlockSize>(
                                  new ScaleGaugeError(distance)),
                              nullptr, pose);
    return;
  }
}

// Holds every used camera's aspect ratio (AspectError) at its start.
void AddAspectConditions(const std::vector<bool>& camera_used,
                         std::vector<std::array<double, kNumIntrinsics>>* intrinsics,
                         ceres::Problem* problem) {
  for (size_t c = 0; c < camera_used.size(); ++c) {
    if (!camera_used[c]) continue;
    double* block = (*intrinsics)[c].data();
    problem->AddResidualBlock(new ceres::AutoDiffCostFunction<AspectError, 1, kNumIntrinsics>(
                                  new AspectError(block[1] / block[0])),
                              nullptr, block);
  }
}

// The wand blocks' manifolds (a point's direction held) and their elimination group.
void ConfigureWands(const std::vector<bool>& wand_used, bool point,
                    std::vector<std::array<double, kWandBlockSize>>* wands,
                    ceres::ParameterBlockOrdering* ordering, ceres::Problem* problem) {
  for (size_t w = 0; w < wand_used.size(); ++w) {
    if (!wand_used[w]) continue;
    double* block = (*wands)[w].data();
    // A one-marker wand is a point: its direction does not reach the residuals and is held.
    if (point) {
      problem->SetManifold(block, new ceres::SubsetManifold(kWandBlockSize, {3, 4, 5}));
    } else {
      problem->SetManifold(block, new WandManifold());
    }
    ordering->AddElementToGroup(block, 0);
  }
}

}  // namespace

BundleAdjustmentSummary WandBundleAdjust(const std::vector<WandObservation>& observations,
                                         const std::vector<double>& markers_m,
                                         const BundleAdjustmentOptions& options,
                                         WandAdjustmentState* state,
                                         const std::vector<ControlPointObservation>& controls) {
  const std::string problem_text = options.Check();
  CheckArgument(problem_text.empty(), problem_text);
  CheckIndices(observations, controls, markers_m.size(), *state);
  const size_t num_cameras = state->cameras.size();
  const size_t num_wands = state->wands.size();
  // Ceres works on copies: `state` changes only when the solution is usable.
  std::vector<std::array<double, kNumIntrinsics>> intrinsics(num_cameras);
  std::vector<std::array<double, kPoseBlockSize>> poses(num_cameras);
  std::vector<WandBlock> wands(num_wands);
  for (size_t c = 0; c < num_cameras; ++c) {
    intrinsics[c] = state->cameras[c].intrinsics;
    poses[c] = PoseBlockFromRigid(state->cameras[c].cam_from_world);
  }
  for (size_t w = 0; w < num_wands; ++w) {
    const Eigen::Vector3d u = state->wands[w].direction.normalized();
    const Eigen::Vector3d& o = state->wands[w].origin;
    wands[w] = {o.x(), o.y(), o.z(), u.x(), u.y(), u.z()};
  }

  ceres::Problem problem;
  ceres::LossFunction* loss =
      options.huber_px > 0.0 ? new ceres::HuberLoss(options.huber_px) : nullptr;
  std::vector<bool> camera_used(num_cameras, false), wand_used(num_wands, false);
  for (const WandObservation& o : observations) {
    problem.AddResidualBlock(
        WandMarkerReprojectionError::Create(markers_m[o.marker] - markers_m.front(), o.pixel), loss,
        intrinsics[o.camera].data(), poses[o.camera].data(), wands[o.wand].data());
    camera_used[o.camera] = true;
    wand_used[o.wand] = true;
  }
  std::array<double, kPoseBlockSize> world_from_lframe;
  AddControlPoints(controls, &intrinsics, &poses, &world_from_lframe, &camera_used, &problem);
  BundleAdjustmentSummary result;
  if (problem.NumResidualBlocks() == 0) {
    result.termination = "NO_RESIDUALS";
    result.message = "no observations";
    return result;
  }
  if (markers_m.size() == 1) {
    if (controls.empty()) AddScaleGauge(camera_used, state->fixed_camera, &poses, &problem);
    if (options.refine_intrinsics) AddAspectConditions(camera_used, &intrinsics, &problem);
  }
  auto* ordering = new ceres::ParameterBlockOrdering;
  for (size_t c = 0; c < num_cameras; ++c) {
    if (!camera_used[c]) continue;
    ConfigureIntrinsics(&problem, intrinsics[c].data(), state->cameras[c].num_distortion,
                        options.refine_intrinsics);
    problem.SetManifold(poses[c].data(), new PoseManifold());
    if (static_cast<int>(c) == state->fixed_camera)
      problem.SetParameterBlockConstant(poses[c].data());
    ordering->AddElementToGroup(intrinsics[c].data(), 1);
    ordering->AddElementToGroup(poses[c].data(), 1);
  }
  if (!controls.empty()) ordering->AddElementToGroup(world_from_lframe.data(), 1);
  ConfigureWands(wand_used, markers_m.size() == 1, &wands, ordering, &problem);

  result = SolveBundleAdjustment(options, ordering, &problem);
  if (!result.usable) return result;
  for (size_t c = 0; c < num_cameras; ++c) {
    state->cameras[c].intrinsics = intrinsics[c];
    state->cameras[c].cam_from_world = RigidFromPoseBlock(poses[c]);
  }
  for (size_t w = 0; w < num_wands; ++w) {
    state->wands[w].origin = Eigen::Vector3d(wands[w][0], wands[w][1], wands[w][2]);
    state->wands[w].direction = Eigen::Vector3d(wands[w][3], wands[w][4], wands[w][5]).normalized();
  }
  return result;
}

std::vector<double> WandReprojectionErrors(const std::vector<WandObservation>& observations,
                                           const std::vector<double>& markers_m,
                                           const WandAdjustmentState& state) {
  std::vector<double> errors;
  errors.reserve(observations.size());
  for (const WandObservation& o : observations) {
    const Eigen::Vector3d point =
        state.wands.at(o.wand).Marker(markers_m.at(o.marker) - markers_m.front());
    const std::optional<Eigen::Vector2d> pixel = state.cameras.at(o.camera).Project(point);
    errors.push_back(pixel ? (*pixel - o.pixel).norm() : std::numeric_limits<double>::infinity());
  }
  return errors;
}

}  // namespace hamilton
