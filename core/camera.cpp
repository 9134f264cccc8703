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

Eigen::Vector2d DistortWithJacobian(const double* k, const Eigen::Vector2d& x, Eigen::Matrix2d* J) {
  const double u = x.x(), v = x.y();
  const double r2 = u * u + v * v;
  const double num = 1.0 + r2 * (k[kK1] + r2 * (k[kK2] + r2 * k[kK3]));
  const double den = 1.0 + r2 * (k[kK4] + r2 * (k[kK5] + r2 * k[kK6]));
  const double d_num = k[kK1] + r2 * (2.0 * k[kK2] + 3.0 * r2 * k[kK3]);  // d num / d r2
  const double d_den = k[kK4] + r2 * (2.0 * k[kK5] + 3.0 * r2 * k[kK6]);
  // Without the rational terms (k4 = k5 = k6 = 0, the usual lens) den is exactly 1 and d_den
  // exactly 0: the quotients below are then num and d_num, bit for bit, without two divisions.
  double radial = num, d_radial = d_num;  // d radial / d r2
  if (!(den == 1.0 && d_den == 0.0 && std::isfinite(num))) {
    radial = num / den;
    d_radial = (d_num * den - num * d_den) / (den * den);
  }
  const double p1 = k[kP1], p2 = k[kP2];
  const Eigen::Vector2d distorted(u * radial + 2.0 * p1 * u * v + p2 * (r2 + 2.0 * u * u),
                                  v * radial + p1 * (r2 + 2.0 * v * v) + 2.0 * p2 * u * v);
  const double cross = 2.0 * u * v * d_radial + 2.0 * p1 * u + 2.0 * p2 * v;
  (*J)(0, 0) = radial + 2.0 * u * u * d_radial + 2.0 * p1 * v + 6.0 * p2 * u;
  (*J)(0, 1) = cross;
  (*J)(1, 0) = cross;
  (*J)(1, 1) = radial + 2.0 * v * v * d_radial + 6.0 * p1 * v + 2.0 * p2 * u;
  return distorted;
}

Eigen::Vector2d Camera::UndistortToNormalized(const Eigen::Vector2d& pixel) const {
  // Newton's method on distort(x) = target with the analytic Jacobian, starting from the
  // distorted coordinates. A step that does not reduce the residual is halved, which keeps strongly
  // distorted lenses (|k1| ~ 0.3) converging near the image corners.
  const Eigen::Vector2d target((pixel.x() - cx()) / fx(), (pixel.y() - cy()) / fy());
  const double* k = intrinsics.data();
  Eigen::Vector2d x = target;
  Eigen::Matrix2d J;
  Eigen::Vector2d residual = DistortWithJacobian(k, x, &J) - target;
  double cost = residual.squaredNorm();
  for (int iteration = 0; iteration < 50 && cost > 1e-32; ++iteration) {
    const Eigen::Vector2d step = J.partialPivLu().solve(residual);
    if (!step.allFinite()) break;
    bool improved = false;
    for (double scale = 1.0; scale > 1e-4; scale *= 0.5) {
      Eigen::Matrix2d J_new;
      const Eigen::Vector2d x_new = x - scale * step;
      const Eigen::Vector2d residual_new = DistortWithJacobian(k, x_new, &J_new) - target;
      if (residual_new.squaredNorm() < cost) {
        x = x_new;
        J = J_new;
        residual = residual_new;
        cost = residual.squaredNorm();
        improved = true;
        break;
      }
    }
    if (!improved) break;  // converged to rounding, or stuck where the lens model folds over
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
