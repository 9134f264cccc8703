#pragma once
// The residual of one camera's re-solve (reconstruct/camera_resection.h and
// reconstruct/intrinsics_resection.h), in pixels, per point X_world and centroid u (distorted,
// pixel-centre convention):
//   r = ProjectPointInCamera(intrinsics, R_cw (X_world - C_world)) - u,
// with R_cw a unit quaternion (Eigen's x, y, z, w order: ceres::EigenQuaternionManifold), C_world
// the camera centre and the intrinsics in core/camera.h's IntrinsicIndex layout. Two Ceres
// functors share it: the intrinsics as constants (the pose alone) or as a parameter block.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/camera.h"

namespace hamilton {

template <typename T>
void ReprojectionResidual(const T* rotation, const T* center, const T* intrinsics,
                          const Eigen::Vector3d& point_in_world, const Eigen::Vector2d& pixel,
                          T* residuals) {
  const Eigen::Map<const Eigen::Quaternion<T>> q_cw(rotation);
  const Eigen::Map<const Eigen::Matrix<T, 3, 1>> center_in_world(center);
  const Eigen::Matrix<T, 3, 1> point_in_cam = q_cw * (point_in_world.cast<T>() - center_in_world);
  T projected[2];
  ProjectPointInCamera(intrinsics, point_in_cam.data(), projected);
  residuals[0] = projected[0] - T(pixel.x());
  residuals[1] = projected[1] - T(pixel.y());
}

// Parameter blocks: rotation (4), centre (3); the intrinsics are constants of the functor.
class PoseReprojectionError {
 public:
  PoseReprojectionError(const double* intrinsics, const Eigen::Vector3d& point_in_world,
                        const Eigen::Vector2d& pixel)
      : intrinsics_(intrinsics), point_in_world_(point_in_world), pixel_(pixel) {}

  template <typename T>
  bool operator()(const T* rotation, const T* center, T* residuals) const {
    T intrinsics[kNumIntrinsics];
    for (int i = 0; i < kNumIntrinsics; ++i) intrinsics[i] = T(intrinsics_[i]);
    ReprojectionResidual(rotation, center, intrinsics, point_in_world_, pixel_, residuals);
    return true;
  }

 private:
  const double* intrinsics_;
  const Eigen::Vector3d point_in_world_;
  const Eigen::Vector2d pixel_;
};

// Parameter blocks: rotation (4), centre (3), intrinsics (kNumIntrinsics).
class PoseIntrinsicsReprojectionError {
 public:
  PoseIntrinsicsReprojectionError(const Eigen::Vector3d& point_in_world,
                                  const Eigen::Vector2d& pixel)
      : point_in_world_(point_in_world), pixel_(pixel) {}

  template <typename T>
  bool operator()(const T* rotation, const T* center, const T* intrinsics, T* residuals) const {
    ReprojectionResidual(rotation, center, intrinsics, point_in_world_, pixel_, residuals);
    return true;
  }

 private:
  const Eigen::Vector3d point_in_world_;
  const Eigen::Vector2d pixel_;
};

}  // namespace hamilton
