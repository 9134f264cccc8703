#pragma once
// One Ceres bundle adjustment over every camera's intrinsics and pose and every board pose, from
// the reprojection residuals of the board corners (calib/reprojection_error.h), with a Huber loss.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/rigid3.h"

namespace hamilton {

// The corners one camera saw of one board pose.
struct BoardObservations {
  int camera = 0;  // index into BundleAdjustmentState::cameras
  int board = 0;   // index into BundleAdjustmentState::world_from_board
  std::vector<Eigen::Vector3d> points_in_board;  // metres
  std::vector<Eigen::Vector2d> pixels;           // distorted image, pixel-centre convention
};

struct BundleAdjustmentOptions {
  // Huber loss scale in pixels: residuals beyond it count linearly. 0 turns the loss off.
  double huber_px = 1.5;
  // Refine fx, fy, cx, cy and the camera's num_distortion coefficients (the others stay zero).
  bool refine_intrinsics = true;
  int max_iterations = 200;
  // Ceres's convergence tolerances (relative).
  double function_tolerance = 1e-12;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-12;
  int num_threads = 2;
  // Called after each iteration with its number and the cost (0.5 * sum of robustified squared
  // residuals, pixels squared). Optional.
  std::function<void(int iteration, double cost)> progress;

  std::string Check() const;
};

struct BundleAdjustmentState {
  std::vector<Camera> cameras;            // in/out: intrinsics and cam_from_world
  std::vector<Rigid3d> world_from_board;  // in/out: one per board pose
  // Board poses held constant (the floor board sets the world frame). Empty means none.
  std::vector<bool> board_fixed;
  // A camera whose pose is held constant (the gauge when no board pose is fixed), or -1.
  int fixed_camera = -1;
};

struct BundleAdjustmentSummary {
  bool usable = false;      // Ceres returned a usable solution (converged or hit the limit)
  std::string termination;  // Ceres's termination type: CONVERGENCE, NO_CONVERGENCE, FAILURE...
  std::string message;      // Ceres's message
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  int num_residuals = 0;        // 2 per corner
  int num_free_parameters = 0;  // tangent-space dimension of the parameter blocks that move
  double time_s = 0.0;
};

// Refines `state` in place. Throws std::invalid_argument on bad options or indices.
BundleAdjustmentSummary BundleAdjust(const std::vector<BoardObservations>& observations,
                                     const BundleAdjustmentOptions& options,
                                     BundleAdjustmentState* state);

// The reprojection error (pixel distance) of every corner of every observation under `state`.
// A corner behind its camera gets +infinity.
std::vector<std::vector<double>> ReprojectionErrors(
    const std::vector<BoardObservations>& observations, const BundleAdjustmentState& state);

}  // namespace hamilton
