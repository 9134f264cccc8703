#pragma once
// Multi-camera calibration from a wand take, as mocap stages calibrate: static reflections masked
// per camera (core/reflection_mask.h), the wand identified in every frame
// (calib/wand/wand_identification.h), first extrinsics from pairwise essential matrices chained
// over the camera graph and scaled by the wand's length (calib/wand/wand_initial_poses.h), one
// bundle adjustment over every camera's intrinsics and pose and every frame's wand as a rigid body
// (calib/wand/wand_bundle_adjustment.h), a rejection of outlier centroids and a second adjustment;
// then the L-frame on the floor sets the world frame (calib/wand/lframe.h). Without an L-frame
// the root camera's frame is the world frame (not Z-up: `hamilton calibrate` warns).
// One- and two-marker wands (calib/wand/short_wand.h): the wand is the frame's only blobs; a
// two-marker wand's ends are ordered by the first poses' epipolar geometry and it is a rigid body
// of its known length as before; a one-marker wand is a free point per frame, and the L-frame,
// then required, gives the rig its scale (lframe.h LFrameScale) and its world, then joins a last
// adjustment as control points.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "calib/bundle_adjustment.h"
#include "calib/wand/lframe.h"
#include "calib/wand/wand_identification.h"
#include "calib/wand/wand_initial_poses.h"
#include "core/centroids.h"
#include "core/reflection_mask.h"
#include "core/rig.h"

namespace hamilton {

struct WandCalibrationOptions {
  ReflectionMaskOptions reflections;
  WandIdentificationOptions identification;
  WandPairOptions pairs;
  BundleAdjustmentOptions bundle_adjustment;
  LFrameOptions lframe;
  // Distortion coefficients refined (and written to rig.toml): 4 is k1, k2, p1, p2.
  int num_distortion = 4;
  // A camera that identified the wand in fewer frames is left out of the rig (with a warning).
  int min_frames_per_camera = 20;
  // First-guess wands whose triangulated length is off by more than this share are not adjusted.
  double max_length_error = 0.25;
  // After the first adjustment, centroids beyond outlier_sigmas times the robust noise estimate
  // (median error / 1.1774), but never those under min_outlier_px, are dropped and the adjustment
  // runs again. 0 skips this.
  double outlier_sigmas = 5.0;
  double min_outlier_px = 0.5;
  // A one-marker wand: once the L-frame has set the scale and the world, adjust again with the
  // L-frame's markers as control points (calib/wand/wand_bundle_adjustment.h). False keeps the
  // free-point adjustment scaled and moved by the L-frame afterwards (the comparison of
  // docs/wand_calibration.md).
  bool lframe_in_adjustment = true;
  // With it, the free-point adjustments before it stop after this many iterations each: they only
  // bring the rig near enough for the L-frame's matching, and in their flat valley (the
  // intrinsics' near-projective ambiguity) Ceres would spend hundreds of iterations, logging
  // failed Cholesky factorizations, on what the control points then settle (tiny, seed 7: 404
  // iterations in all before this cap, about 105 with it).
  int one_marker_free_iterations = 50;
  // A one-marker wand: before that adjustment, find its points again in every camera under the
  // adjusted cameras (calib/wand/short_wand.h ReidentifyPoints, within the outlier threshold):
  // the frames in which a camera also saw a spurious blob come back.
  bool reidentify_one_marker = true;
  // Optional progress: stage name, steps done, steps in all (0 when unknown).
  std::function<void(const std::string& stage, int done, int total)> progress;

  std::string Check() const;  // empty when valid, the sub-options' checks included
};

struct WandCalibrationInput {
  std::string name;
  Camera first;            // size and first intrinsics (its pose is ignored)
  CameraCentroids wand;    // calibration/wand/<camera>.csv
  CameraCentroids lframe;  // calibration/lframe/<camera>.csv; may have no frames
  std::string wand_file;   // names the source in messages
  std::string lframe_file;
};

struct WandCameraSummary {
  std::string name;
  bool calibrated = false;         // in the rig
  int reflections = 0;             // static reflections masked
  int frames_identified = 0;       // frames in which the wand was found
  int points_used = 0;             // centroids in the final adjustment
  int outliers = 0;                // centroids dropped as outliers
  double rms_px = 0.0;             // per residual component, sqrt(sum |r|^2 / 2N), pixels
  double mean_ray_error_mm = 0.0;  // mean distance of the adjusted markers to the centroids' rays
  std::vector<Eigen::Vector2d> pixels;  // the centroids used (the coverage picture)
};

struct WandCalibrationSummary {
  std::vector<WandCameraSummary> cameras;  // in the order of the inputs
  std::vector<std::string> warnings;       // cameras left out, and why
  int points_used = 0;
  int frames_used = 0;  // wand poses in the adjustment
  double rms_px = 0.0;
  double sigma_estimate_px = 0.0;  // sqrt(sum r^2 / (2N - p))
  double mean_ray_error_mm = 0.0;
  // The wand's length (first to last marker) triangulated frame by frame through the calibrated
  // rig as free points, mm (none for a one-marker wand: wand_length_frames 0).
  double wand_length_mean_mm = 0.0;
  double wand_length_sd_mm = 0.0;
  int wand_length_frames = 0;
  // The lengths behind the mean and sd (the frames within 5 % of the median), mm.
  std::vector<double> wand_length_samples_mm;
  bool lframe_used = false;  // the L-frame set the world frame (else the root camera)
  LFrameSummary lframe;
  std::string root_camera;
  std::string termination;
  int iterations = 0;  // of both adjustments
  int num_free_parameters = 0;
  double time_s = 0.0;
};

// Calibrates the rig from the inputs' wand takes (and L-frame takes, when `lframe_layout` is not
// empty and a camera has L-frame frames). The rig holds the calibrated cameras only. Throws
// InputError naming a camera's file when fewer than two cameras can be calibrated or the L-frame
// is not found or ambiguous, or for a one-marker wand without an L-frame take (naming the first
// camera's L-frame file); std::invalid_argument on bad options or markers_m (at least one
// marker, strictly increasing).
Rig CalibrateWand(const std::vector<double>& markers_m,
                  const std::vector<Eigen::Vector3d>& lframe_layout,
                  const std::vector<WandCalibrationInput>& cameras,
                  const WandCalibrationOptions& options, WandCalibrationSummary* summary);

// Reads `dir`'s session.toml ([session] cameras and image_size, [wand], [lframe], [intrinsics]),
// calibration/wand/<camera>.csv and calibration/lframe/<camera>.csv, and calibrates. First
// intrinsics: `first_intrinsics` when given (a board calibration), else
// calibration/intrinsics.toml when present, else [intrinsics] focal_px with the principal point at
// the image centre and no distortion. Does not write rig.toml.
Rig CalibrateWandSession(const std::filesystem::path& dir, const WandCalibrationOptions& options,
                         WandCalibrationSummary* summary, const Rig* first_intrinsics = nullptr);

// The coverage picture of one camera: an image of its size, black, with the wand centroids used
// drawn in white; PNG, written atomically.
void WriteWandCoveragePng(const std::filesystem::path& path, const Camera& camera,
                          const std::vector<Eigen::Vector2d>& pixels);

}  // namespace hamilton
