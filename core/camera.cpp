#include "core/camera.h"

#include <cmath>
#include <vector>

#include <Eigen/Dense>

#include "core/error.h"

namespace hamilton {

Eigen::Matrix3d Camera::K() const {
  Eigen::Matrix3d k = Eigen::Matrix3d::Identity();
  k(0, 0) = fx();
  k(1, 1) = fy();
  k(0, 2) = cx();
  k(1, 2) = cy();
  return k;
}

std::optional<Eigen::Vector2d> Camera::Project(const Eigen::Vector3d& point_in_world,
                                               double min_depth) const {
  const Eigen::Vector3d p = cam_from_world * point_in_world;
  if (!(p.z() > min_depth)) return std::nullopt;
  Eigen::Vector2d pixel;
  ProjectPointInCamera(intrinsics.data(), p.data(), pixel.data());
  return pixel;
}

bool Camera::InImage(const Eigen::Vector2d& pixel, double margin) const {
  return pixel.x() >= -0.5 + margin && pixel.y() >= -0.5 + margin &&
         pixel.x() < width - 0.5 - margin && pixel.y() < height - 0.5 - margin;
}

Eigen::Vector2d Camera::UndistortToNormalized(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d target((pixel.x() - cx()) / fx(), (pixel.y() - cy()) / fy());
  Eigen::Vector2d x = target;
  for (int iteration = 0; iteration < 20; ++iteration) {
    // Forward-mode Jacobian by central differences is accurate enough here and avoids a second
    // hand-written derivative: step 1e-7 on coordinates of order 1 gives ~1e-14 error.
    Eigen::Vector2d d;
    DistortNormalized(intrinsics.data(), x.x(), x.y(), &d.x(), &d.y());
    const Eigen::Vector2d residual = d - target;
    if (residual.squaredNorm() < 1e-30) break;
    Eigen::Matrix2d J;
    const double h = 1e-7;
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      Eigen::Vector2d dp, dm;
      DistortNormalized(intrinsics.data(), xp.x(), xp.y(), &dp.x(), &dp.y());
      DistortNormalized(intrinsics.data(), xm.x(), xm.y(), &dm.x(), &dm.y());
      J.col(j) = (dp - dm) / (2 * h);
    }
    x -= J.partialPivLu().solve(residual);
  }
  return x;
}

Eigen::Vector3d Camera::RayInWorld(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d n = UndistortToNormalized(pixel);
  return (cam_from_world.rotation.conjugate() * Eigen::Vector3d(n.x(), n.y(), 1.0)).normalized();
}

Camera MakeCamera(const std::string& name, int width, int height, const Eigen::Matrix3d& K,
                  const std::vector<double>& distortion, const Rigid3d& cam_from_world) {
  const size_t n = distortion.size();
  CheckArgument(n == 0 || n == 4 || n == 5 || n == 8 || n == 12 || n == 14,
                "camera " + name + ": distortion needs 0, 4, 5, 8, 12 or 14 coefficients");
  Camera camera;
  camera.name = name;
  camera.width = width;
  camera.height = height;
  camera.intrinsics.fill(0.0);
  camera.intrinsics[kFx] = K(0, 0);
  camera.intrinsics[kFy] = K(1, 1);
  camera.intrinsics[kCx] = K(0, 2);
  camera.intrinsics[kCy] = K(1, 2);
  for (size_t i = 0; i < std::min<size_t>(n, 8); ++i) camera.intrinsics[kK1 + i] = distortion[i];
  for (size_t i = 8; i < n; ++i) {
    CheckArgument(distortion[i] == 0.0,
                  "camera " + name + ": thin-prism and tilt coefficients are not supported");
  }
  camera.num_distortion = static_cast<int>(std::min<size_t>(n, 8));
  camera.cam_from_world = cam_from_world;
  return camera;
}

}  // namespace hamilton
