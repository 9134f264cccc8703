#pragma once
// One Ceres bundle adjustment of a wand take: every camera's intrinsics and pose and every frame's
// wand (a rigid 5-DoF body of the known geometry, calib/wand/wand_reprojection_error.h), from the
// identified marker centroids, with the robust loss and solver settings of
// BundleAdjustmentOptions. One camera's pose is held (the gauge); the wand's length fixes the
// scale. A one-marker wand is a free 3D point per frame (its direction held) and leaves the scale
// free: one camera's distance from the held camera is kept at its start (a gauge condition), the
// L-frame sets the scale after. Control points (the L-frame's markers, whose layout defines the
// world) may join the adjustment: each camera's mean view of a marker at its known world position
// (the L-frame held fixed in the world it defines), weighted as the centroids it averages; they
// are then the gauge (world and scale), and no camera is held.

#include <vector>

#include <Eigen/Core>

#include "calib/bundle_adjustment.h"
#include "core/camera.h"

namespace hamilton {

// One identified marker centroid.
struct WandObservation {
  int camera = 0;  // index into WandAdjustmentState::cameras
  int wand = 0;    // index into WandAdjustmentState::wands
  int marker = 0;  // index into markers_m
  Eigen::Vector2d pixel;
};

// A frame's wand: the first marker and the unit direction towards the last, world, metres.
struct WandPose {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
  Eigen::Vector3d Marker(double distance_m) const { return origin + distance_m * direction; }
};

// A point of known world position seen by a camera: an L-frame marker at its layout position
// ([lframe] markers_m defines the world), the mean of `frames` centroids of it. Its residual counts
// as `frames` centroids of the wand's noise (the mean's noise is sigma / sqrt(frames)).
struct ControlPointObservation {
  int camera = 0;  // index into WandAdjustmentState::cameras
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();  // metres
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();           // distorted, pixel-centre convention
  int frames = 1;
};

struct WandAdjustmentState {
  std::vector<Camera> cameras;  // in/out
  std::vector<WandPose> wands;  // in/out
  // Its pose is held constant (the gauge); -1 holds none, which needs control points.
  int fixed_camera = 0;
};

// Refines `state` in place (only when Ceres returns a usable solution). `markers_m` as in
// session.toml; `controls` as above (no robust loss: they are matched to a layout). With controls
// the one-marker scale gauge is not added (the controls' distances give the scale). Throws
// std::invalid_argument on bad options or indices, or no fixed camera without controls.
BundleAdjustmentSummary WandBundleAdjust(const std::vector<WandObservation>& observations,
                                         const std::vector<double>& markers_m,
                                         const BundleAdjustmentOptions& options,
                                         WandAdjustmentState* state,
                                         const std::vector<ControlPointObservation>& controls = {});

// The pixel error of every observation under `state` (+infinity behind the camera).
std::vector<double> WandReprojectionErrors(const std::vector<WandObservation>& observations,
                                           const std::vector<double>& markers_m,
                                           const WandAdjustmentState& state);

}  // namespace hamilton
