#pragma once
// The reprojection residual of one wand marker, as Ceres's AutoDiffCostFunction differentiates it.
// Each frame's wand is a rigid body of the known geometry with 5 degrees of freedom: the position
// of its first marker and its direction, a unit vector (ceres::SphereManifold<3>).
//
// Parameter blocks:
//   intrinsics[kNumIntrinsics]   fx, fy, cx, cy (pixels), k1, k2, p1, p2, k3, k4, k5, k6
//   cam_from_world[7]            quaternion x, y, z, w (Eigen order), then translation (metres)
//   wand[6]                      first marker o (world, metres), then direction u (unit)
// Residual (pixels): x_world = o + d * u with d the marker's distance from the first marker
// ([wand] markers_m), x_cam = R_cw * x_world + t_cw, r = ProjectPointInCamera(intrinsics, x_cam) -
// u_px, u_px the identified centroid (distorted, pixel-centre convention). Unwhitened: all
// centroids share one noise level, so the RMS of r is the reprojection error the summaries report.

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "calib/reprojection_error.h"
#include "core/camera.h"

namespace hamilton {

constexpr int kWandBlockSize = 6;

class WandMarkerReprojectionError {
 public:
  WandMarkerReprojectionError(double distance_m, const Eigen::Vector2d& pixel)
      : distance_m_(distance_m), pixel_(pixel) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* cam_from_world, const T* wand, T* residuals) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_cw(cam_from_world);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_cw(cam_from_world + 4);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> origin(wand);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> direction(wand + 3);
    const Eigen::Matrix<T, 3, 1> point_in_world = origin + T(distance_m_) * direction;
    const Eigen::Matrix<T, 3, 1> point_in_cam = q_cw * point_in_world + t_cw;
    T pixel[2];
    ProjectPointInCamera(intrinsics, point_in_cam.data(), pixel);
    residuals[0] = pixel[0] - T(pixel_.x());
    residuals[1] = pixel[1] - T(pixel_.y());
    return true;
  }

  static ceres::CostFunction* Create(double distance_m, const Eigen::Vector2d& pixel) {
    return new ceres::AutoDiffCostFunction<WandMarkerReprojectionError, 2, kNumIntrinsics,
                                           kPoseBlockSize, kWandBlockSize>(
        new WandMarkerReprojectionError(distance_m, pixel));
  }

 private:
  const double distance_m_;
  const Eigen::Vector2d pixel_;
};

}  // namespace hamilton
