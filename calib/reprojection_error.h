#pragma once
// The reprojection residual of one board corner, as Ceres's AutoDiffCostFunction differentiates it.
//
// Parameter blocks (all as Ceres holds them):
//   intrinsics[kNumIntrinsics]   fx, fy, cx, cy (pixels) and k1, k2, p1, p2, k3, k4, k5, k6
//   cam_from_world[7]            quaternion x, y, z, w (Eigen order, EigenQuaternionManifold), then
//                                translation (metres)
//   world_from_board[7]          likewise
// Residual (pixels):
//   x_world = R_wb * X_board + t_wb,   x_cam = R_cw * x_world + t_cw,
//   r = ProjectPointInCamera(intrinsics, x_cam) - u,
// with X_board the corner on the board and u its detected pixel (distorted, pixel-centre
// convention). Pixels are whitened by one common sigma, so the residual stays in pixels: the RMS of
// r over all corners is the reprojection error the summaries report.

#include <array>

#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/camera.h"

namespace hamilton {

// Pose parameter block layout: quaternion coefficients (x, y, z, w) then translation.
constexpr int kPoseBlockSize = 7;

class BoardCornerReprojectionError {
 public:
  BoardCornerReprojectionError(const Eigen::Vector3d& point_in_board, const Eigen::Vector2d& pixel)
      : point_in_board_(point_in_board), pixel_(pixel) {}

  template <typename T>
  bool operator()(const T* intrinsics, const T* cam_from_world, const T* world_from_board,
                  T* residuals) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_cw(cam_from_world);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_cw(cam_from_world + 4);
    const Eigen::Map<const Eigen::Quaternion<T>> q_wb(world_from_board);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> t_wb(world_from_board + 4);
    const Eigen::Matrix<T, 3, 1> point_in_world = q_wb * point_in_board_.cast<T>() + t_wb;
    const Eigen::Matrix<T, 3, 1> point_in_cam = q_cw * point_in_world + t_cw;
    T pixel[2];
    ProjectPointInCamera(intrinsics, point_in_cam.data(), pixel);
    residuals[0] = pixel[0] - T(pixel_.x());
    residuals[1] = pixel[1] - T(pixel_.y());
    return true;
  }

  static ceres::CostFunction* Create(const Eigen::Vector3d& point_in_board,
                                     const Eigen::Vector2d& pixel) {
    return new ceres::AutoDiffCostFunction<BoardCornerReprojectionError, 2, kNumIntrinsics,
                                           kPoseBlockSize, kPoseBlockSize>(
        new BoardCornerReprojectionError(point_in_board, pixel));
  }

 private:
  const Eigen::Vector3d point_in_board_;
  const Eigen::Vector2d pixel_;
};

// A Rigid3d as a pose parameter block, and back (the quaternion is normalised on the way back).
inline std::array<double, kPoseBlockSize> PoseBlockFromRigid(const Rigid3d& pose) {
  const Eigen::Quaterniond q = pose.rotation.normalized();
  return {
      q.x(), q.y(), q.z(), q.w(), pose.translation.x(), pose.translation.y(), pose.translation.z()};
}
inline Rigid3d RigidFromPoseBlock(const std::array<double, kPoseBlockSize>& block) {
  return Rigid3d(Eigen::Quaterniond(block[3], block[0], block[1], block[2]).normalized(),
                 Eigen::Vector3d(block[4], block[5], block[6]));
}

}  // namespace hamilton
