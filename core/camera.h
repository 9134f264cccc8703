#pragma once
// The camera model shared by every stage: OpenCV's pinhole with OpenCV's distortion coefficients
// (k1, k2, p1, p2[, k3[, k4, k5, k6]]). Pixel (0, 0) is the centre of the top-left pixel.
// Extrinsics are cam_from_world: x_cam = R * x_world + t (metres).
//
// The projection is templated so that Ceres can differentiate it. It is tested against
// cv::projectPoints and cv::undistortPoints directly (tests/core/camera_test.cpp), never against
// another copy of itself: synthetic/ uses it too, and a shared bug would otherwise cancel out.

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "core/rigid3.h"

namespace hamilton {

// Layout of the intrinsic parameter block: fx, fy, cx, cy (pixels), then the eight distortion
// coefficients in OpenCV order. Unused coefficients are zero.
constexpr int kNumIntrinsics = 12;
enum IntrinsicIndex { kFx = 0, kFy, kCx, kCy, kK1, kK2, kP1, kP2, kK3, kK4, kK5, kK6 };

// Applies OpenCV's distortion to normalised coordinates (x/z, y/z).
template <typename T>
void DistortNormalized(const T* intrinsics, const T& x, const T& y, T* xd, T* yd) {
  const T r2 = x * x + y * y;
  const T r4 = r2 * r2;
  const T r6 = r4 * r2;
  const T* k = intrinsics;
  const T num = T(1) + k[kK1] * r2 + k[kK2] * r4 + k[kK3] * r6;
  T radial;
  if constexpr (std::is_same_v<T, double>) {
    // Without the rational terms (k4 = k5 = k6 = 0, the usual lens) the denominator is exactly 1
    // where num is finite (then so are r2, r4, r6): the quotient is num, bit for bit, without the
    // division. Jets always divide, which keeps their derivatives.
    radial = k[kK4] == 0.0 && k[kK5] == 0.0 && k[kK6] == 0.0 && std::isfinite(num)
                 ? num
                 : num / (T(1) + k[kK4] * r2 + k[kK5] * r4 + k[kK6] * r6);
  } else {
    radial = num / (T(1) + k[kK4] * r2 + k[kK5] * r4 + k[kK6] * r6);
  }
  const T xy = x * y;
  *xd = x * radial + T(2) * k[kP1] * xy + k[kP2] * (r2 + T(2) * x * x);
  *yd = y * radial + k[kP1] * (r2 + T(2) * y * y) + T(2) * k[kP2] * xy;
}

// OpenCV's distortion of normalised coordinates `x` (intrinsics: see IntrinsicIndex) and its 2x2
// Jacobian d distorted / d x, analytic (for the undistortion's Newton steps and the
// triangulation's Gauss-Newton steps).
Eigen::Vector2d DistortWithJacobian(const double* intrinsics, const Eigen::Vector2d& x,
                                    Eigen::Matrix2d* J);

// Projects a point in the camera frame to a pixel. The caller checks that point_in_cam[2] > 0.
template <typename T>
void ProjectPointInCamera(const T* intrinsics, const T* point_in_cam, T* pixel) {
  const T x = point_in_cam[0] / point_in_cam[2];
  const T y = point_in_cam[1] / point_in_cam[2];
  T xd, yd;
  DistortNormalized(intrinsics, x, y, &xd, &yd);
  pixel[0] = intrinsics[kFx] * xd + intrinsics[kCx];
  pixel[1] = intrinsics[kFy] * yd + intrinsics[kCy];
}

struct Camera {
  std::string name;
  int width = 0;                                    // pixels
  int height = 0;                                   // pixels
  std::array<double, kNumIntrinsics> intrinsics{};  // see IntrinsicIndex
  // How many distortion coefficients the model uses (0, 4, 5, 8): what rig.toml writes back and
  // which coefficients calibration may free.
  int num_distortion = 5;
  bool fisheye =
      false;  // read and kept; the fisheye model is not implemented (rig readers refuse it)
  Rigid3d cam_from_world;

  double fx() const { return intrinsics[kFx]; }
  double fy() const { return intrinsics[kFy]; }
  double cx() const { return intrinsics[kCx]; }
  double cy() const { return intrinsics[kCy]; }
  Eigen::Matrix3d K() const;
  Eigen::Vector3d CenterInWorld() const { return cam_from_world.InverseTranslation(); }

  // Pixel of a world point, or nullopt when it is behind the camera (z <= min_depth, metres).
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& point_in_world,
                                         double min_depth = 1e-6) const;
  // True when the pixel lies inside the image (pixel-centre convention: [-0.5, width - 0.5)).
  bool InImage(const Eigen::Vector2d& pixel, double margin = 0.0) const;
  // Normalised undistorted coordinates (x/z, y/z) of a distorted pixel, by iterative inversion of
  // the distortion (Newton with the analytic 2x2 Jacobian and step halving). Agrees with
  // cv::undistortPoints run to convergence to ~1e-12 px over the whole image for realistic lenses,
  // strongly distorted webcams included (tests/core/camera_test.cpp). Where the lens model folds
  // over (far outside the calibrated field) it returns the best point found.
  Eigen::Vector2d UndistortToNormalized(const Eigen::Vector2d& pixel) const;
  // The unit viewing ray through a distorted pixel, in the world frame, and the camera centre.
  Eigen::Vector3d RayInWorld(const Eigen::Vector2d& pixel) const;
};

// Builds a camera from a 3x3 matrix and 0, 4, 5, 8 (or 12/14, extras must be zero) coefficients.
Camera MakeCamera(const std::string& name, int width, int height, const Eigen::Matrix3d& K,
                  const std::vector<double>& distortion, const Rigid3d& cam_from_world);

}  // namespace hamilton
