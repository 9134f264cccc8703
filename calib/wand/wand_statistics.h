#pragma once
// What a wand calibration reports (calib/wand/calibrate_wand.h): per camera and overall the
// centroids used, the RMS image error and the mean ray error, and the wand's length triangulated
// frame by frame through the calibrated rig; and the triangulation of one wand marker that the
// first wand poses use too.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "calib/wand/calibrate_wand.h"
#include "calib/wand/wand_bundle_adjustment.h"
#include "calib/wand/wand_initial_poses.h"
#include "core/camera.h"

namespace hamilton {

// The point nearest to the rays of marker `m` in frame `frame` from the `active` cameras that
// identified the wand there (world, metres); nullopt for fewer than two.
std::optional<Eigen::Vector3d> TriangulateWandMarker(const std::vector<Camera>& cameras,
                                                     const std::vector<bool>& active,
                                                     const WandSightings& sightings, int frame,
                                                     int m);

// Fills the per-camera points_used, pixels, rms_px, mean_ray_error_mm of summary->cameras (sized
// like state.cameras) and the overall points_used, rms_px, mean_ray_error_mm, sigma_estimate_px.
void SummariseWandResiduals(const std::vector<WandObservation>& observations,
                            const std::vector<double>& markers_m, const WandAdjustmentState& state,
                            int num_free_parameters, WandCalibrationSummary* summary);

// The wand's length (first marker `0` to marker `last`) triangulated as free points in every frame
// of [0, num_frames) that two active cameras saw; mean and sd (mm) over the frames within 5 % of
// the median (a misidentified frame would dominate a plain mean).
void SummariseWandLength(const std::vector<Camera>& cameras, const std::vector<bool>& active,
                         const WandSightings& sightings, int last, int num_frames,
                         WandCalibrationSummary* summary);

}  // namespace hamilton
