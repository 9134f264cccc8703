#pragma once
// Multi-camera calibration from board corner observations: per-camera intrinsics
// (cv::calibrateCamera), first extrinsics through the board views cameras share (maximum spanning
// tree of the camera graph), the world frame from the board on the floor, then one bundle
// adjustment over everything, a rejection of outlier corners, and a second bundle adjustment.
//
// World frame: with a floor view (any camera saw the floor take), the floor board's pose is held at
// WorldFromFloorBoard() (core/board.h) during the adjustment, which fixes the gauge; nothing else
// is fixed. Without one, the first camera's frame is the world frame (its pose is held at the
// identity), which is not Z-up: `hamilton calibrate` warns.

#include <array>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "calib/board_views.h"
#include "calib/bundle_adjustment.h"
#include "calib/intrinsics_init.h"
#include "calib/pose_averaging.h"
#include "calib/session_corners.h"
#include "core/board.h"
#include "core/centroids.h"
#include "core/rig.h"

namespace hamilton {

struct RigCalibrationOptions {
  BoardViewOptions views;
  IntrinsicsInitOptions intrinsics;  // intrinsics.num_distortion is the model the rig gets
  PoseAveragingOptions averaging;
  BundleAdjustmentOptions bundle_adjustment;
  // After the first adjustment, corners whose reprojection error exceeds outlier_sigmas times the
  // robust noise estimate (median error / 1.1774, the Rayleigh median) are dropped, but never those
  // under min_outlier_px; then the adjustment runs again (when any went). outlier_sigmas = 0 skips
  // this.
  double outlier_sigmas = 5.0;
  double min_outlier_px = 0.5;
  // Optional progress: stage name ("intrinsics", "bundle adjustment", ...), steps done, steps in
  // all (0 when unknown).
  std::function<void(const std::string& stage, int done, int total)> progress;

  std::string Check() const;
};

// One camera of a calibration.
struct RigCalibrationInput {
  std::string name;
  int width = 0;                 // pixels
  int height = 0;                // pixels
  CameraCorners calibration;     // the moving board, frames synchronised across cameras by index
  CameraCorners floor;           // the board on the floor; may have no frames
  std::string calibration_file;  // names the source in error messages (may be empty)
  std::string floor_file;
};

struct CameraCalibrationSummary {
  std::string name;
  int num_views = 0;         // views in the bundle adjustment (the floor counts as one)
  int num_observations = 0;  // corners in the final adjustment
  int num_outliers = 0;      // corners dropped as outliers
  // RMS reprojection errors are per residual component, sqrt(sum (dx^2 + dy^2) / 2N), pixels: with
  // Gaussian noise of sigma per axis they tend to sigma * sqrt((2N - p) / 2N). (OpenCV's
  // calibrateCamera reports sqrt(sum (dx^2 + dy^2) / N), sqrt(2) times larger.)
  double init_rms_px = 0.0;  // cv::calibrateCamera's RMS over its subset of views
  double rms_px = 0.0;       // final RMS reprojection error over num_observations corners
};

struct RigCalibrationSummary {
  std::vector<CameraCalibrationSummary> cameras;
  double rms_px = 0.0;          // over all corners of the final adjustment
  int num_observations = 0;     // corners
  int num_board_poses = 0;      // frames of the take seen by at least one camera, plus the floor
  int num_free_parameters = 0;  // of the final adjustment
  // sqrt(sum r^2 / (2N - p)): the noise sigma the residuals imply, pixels, corrected for the
  // parameters fitted (the RMS itself is about sigma * sqrt((2N - p) / 2N)).
  double sigma_estimate_px = 0.0;
  bool floor_used = false;  // the floor view set the world frame (else the first camera did)
  std::string root_camera;  // where the spanning tree started
  std::string termination;  // Ceres's, of the final adjustment
  std::string message;
  int iterations = 0;   // of both adjustments
  double time_s = 0.0;  // the whole calibration, seconds
};

// Calibrates the rig. Throws InputError (naming the camera's file) when a camera has too few usable
// views or shares no view with the others, when fewer than 2 cameras are given or a size is not
// positive; std::invalid_argument on bad options; std::runtime_error when the adjustment fails.
Rig CalibrateRig(const BoardConfig& board, const std::vector<RigCalibrationInput>& cameras,
                 const RigCalibrationOptions& options, RigCalibrationSummary* summary);

// Reads `dir`/session.toml ([session] cameras and image_size, [board]),
// calibration/<camera>.corners.csv and, where present, calibration/floor/<camera>.corners.csv, and
// calibrates. Cameras whose take is images (calibration/<camera>/NNNNNN.png, floor/<camera>.png)
// or a video (calibration/<camera>.mp4, .mkv, ...) and have no corner file (or all of them, with
// `corner_options.overwrite`) get their corners detected and written first
// (calib/session_corners.h); without [session].image_size the images give the size.
// `corner_summary` (may be null) tells what the detection did. Does not write rig.toml.
Rig CalibrateSession(const std::filesystem::path& dir, const RigCalibrationOptions& options,
                     RigCalibrationSummary* summary,
                     const SessionCornerOptions& corner_options = {},
                     SessionCornerSummary* corner_summary = nullptr);

}  // namespace hamilton
