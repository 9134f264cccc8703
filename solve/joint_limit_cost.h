#pragma once
// Joint limits as soft costs in the IK. A limit bounds the Euler angles of the joint: the rotation
// from the parent's anatomical axes to the segment's, both fixed in their (rigid) segments, in an
// intrinsic Tait-Bryan sequence ("YXZ": flexion first), as a clinical joint angle is. The
// cost is zero inside the box and grows quadratically outside: with s the stiffness (metres per
// radian) and a an angle, the residual is s * (a - max) above, s * (a - min) below, 0 between, so
// one degree beyond a limit weighs like s * 17.5 mm of marker error.

#include <array>
#include <memory>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/rotation/euler.h"

namespace hamilton {

struct IkJointLimit {
  int segment = 0;  // index into Skeleton::segments (not the root)
  // The anatomical axes (columns) of the parent in the parent's frame (P) and of the segment in
  // the segment's frame (A): the angles are those of P^T R(q) A, q the segment's joint rotation.
  Eigen::Matrix3d parent_axes = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  std::string sequence = "YXZ";  // intrinsic Tait-Bryan (core/rotation/euler.h)
  Eigen::Vector3d min_rad = Eigen::Vector3d::Constant(-M_PI);
  Eigen::Vector3d max_rad = Eigen::Vector3d::Constant(M_PI);

  // Empty when valid (an intrinsic Tait-Bryan sequence, min <= max within [-pi, pi], orthonormal
  // axes), else what is wrong.
  std::string Check() const;
};

// The Euler angles of the rotation matrix `r` in the intrinsic Tait-Bryan sequence `axes`
// (r = R_i(a0) R_j(a1) R_k(a2)); templated for Ceres's jets.
template <typename T>
Eigen::Matrix<T, 3, 1> TaitBryanAngles(const Eigen::Matrix<T, 3, 3>& r,
                                       const std::array<int, 3>& a) {
  using std::asin;
  using std::atan2;
  const int i = a[0], j = a[1], k = a[2];
  const T e = ((j - i + 3) % 3 == 1) ? T(1) : T(-1);  // +1 for cyclic (XYZ, YZX, ZXY)
  T s = e * r(i, k);
  if (s > T(1)) s = T(1);
  if (s < T(-1)) s = T(-1);
  return {atan2(-e * r(j, k), r(k, k)), asin(s), atan2(-e * r(i, j), r(i, i))};
}

class JointLimitCost {
 public:
  JointLimitCost(double stiffness_m_per_rad, const IkJointLimit& limit)
      : stiffness_(stiffness_m_per_rad),
        limit_(limit),
        axes_(EulerSequence::Parse(limit.sequence).axes) {}

  template <typename T>
  bool operator()(const T* rotation_ptr, T* residual) const {
    const Eigen::Quaternion<T> q =
        Eigen::Map<const Eigen::Quaternion<T>>(rotation_ptr).normalized();
    const Eigen::Matrix<T, 3, 1> angles = TaitBryanAngles<T>(
        limit_.parent_axes.transpose().cast<T>() * q.toRotationMatrix() * limit_.axes.cast<T>(),
        axes_);
    for (int c = 0; c < 3; ++c) {
      const T over = angles[c] - T(limit_.max_rad[c]);
      const T under = angles[c] - T(limit_.min_rad[c]);
      residual[c] = T(stiffness_) * (over > T(0) ? over : under < T(0) ? under : T(0));
    }
    return true;
  }

  static std::unique_ptr<ceres::CostFunction> Create(double stiffness_m_per_rad,
                                                     const IkJointLimit& limit) {
    return std::make_unique<ceres::AutoDiffCostFunction<JointLimitCost, 3, 4>>(
        new JointLimitCost(stiffness_m_per_rad, limit));
  }

 private:
  const double stiffness_;
  const IkJointLimit limit_;
  const std::array<int, 3> axes_;
};

}  // namespace hamilton
