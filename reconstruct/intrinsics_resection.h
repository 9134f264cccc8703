#pragma once
// Re-solving one camera's pose and intrinsics from known 3D points and its 2D centroids of them:
// the repair of a camera whose lens was knocked too (hamilton reconstruct --bump-intrinsics,
// reconstruct/bump_check.h). The residual is camera_resection's
// (reconstruct/reprojection_residual.h) with the intrinsics a parameter block; Ceres, the same
// Huber loss, started from the camera as given (its pose re-solved, its intrinsics those before
// the knock).
//
// Which parameters are freed (each further step a chi-square test on the whitened cost, as the
// pose-only re-solve decides when to free the centre, reconstruct/camera_resection.h):
//   1. the rotation, fx and fy, the centre fixed (a knock turns the camera about its mount; a
//      knocked lens changes its focal length);
//   2. cx and cy too, kept only when freeing them lowers the cost by more than
//      principal_point_chi2 (chi-square with 2 degrees of freedom, 13.8 at p = 0.001): a shift of
//      the principal point and a small turn move a distant volume's images nearly alike, so a
//      needless free principal point trades against the rotation (measured on `tiny`: a pure
//      0.1 deg turn re-solved 0.042 deg off with cx, cy always free; docs/bumped_cameras.md);
//   3. k1 and k2 too, kept only when that lowers the cost by more than distortion_chi2 (2
//      degrees of freedom): a stretch of a take seldom fills the image corners that determine the
//      distortion, and the board's calibration of it is better than a needless refit;
//   4. the centre too, kept only when that lowers the cost by more than
//      ResectionOptions::translation_chi2 (3 degrees of freedom).
// p1, p2 and k3..k6 stay as they were. The noise variance of each test comes from the fit with
// more parameters. The standard errors of the freed intrinsics are reported: sigma^2 (J^T J)^-1
// (ceres::Covariance) with sigma^2 the residuals' variance per component.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "reconstruct/camera_resection.h"

namespace hamilton {

struct IntrinsicsResectionOptions {
  // cx and cy are freed when that lowers the whitened cost by more than this (chi-square, 2
  // degrees of freedom, 13.8 at p = 0.001). 0: always; negative: never.
  double principal_point_chi2 = 13.8;
  // k1 and k2 are freed when that lowers the whitened cost by more than this (chi-square, 2
  // degrees of freedom, 13.8 at p = 0.001). 0: always; negative: never.
  double distortion_chi2 = 13.8;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct IntrinsicsResectionSummary {
  ResectionSummary pose;               // solved, points, center_moved, rms_px of the final fit
  bool principal_point_freed = false;  // cx and cy were re-solved (step 2)
  double principal_point_gain = 0.0;   // the chi-square statistic of step 2 (0 when not tried)
  bool distortion_freed = false;       // k1 and k2 were re-solved (step 3)
  double distortion_gain = 0.0;        // the chi-square statistic of step 3 (0 when not tried)
  // Standard errors (pixels; k1, k2 unitless) of fx, fy, cx, cy, k1, k2 in the final fit (0 for
  // those kept); all 0 when Ceres could not compute them.
  std::array<double, 6> standard_error{};
};

// `camera` with its pose and intrinsics re-solved so that it best projects points_in_world[i]
// onto pixels[i]. Returns `camera` unchanged when it cannot solve (summary->pose.solved false).
// Throws std::invalid_argument for invalid options or sizes.
Camera ResectCameraAndIntrinsics(const Camera& camera,
                                 const std::vector<Eigen::Vector3d>& points_in_world,
                                 const std::vector<Eigen::Vector2d>& pixels,
                                 const ResectionOptions& resection = {},
                                 const IntrinsicsResectionOptions& options = {},
                                 IntrinsicsResectionSummary* summary = nullptr);

}  // namespace hamilton
