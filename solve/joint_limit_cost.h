#pragma once
// Joint limits as soft costs in the IK, in one of two forms:
// - per-axis ranges of the Euler angles, in an intrinsic Tait-Bryan sequence ("YXZ": flexion
//   first), of the rotation from the parent's anatomical axes to the segment's, both fixed in their
//   (rigid) segments, as a clinical joint angle is;
// - swing-twist (core/rotation/swing_twist.h) of the joint's rotation from the rest pose (the
//   static pose of a calibrated subject), written in the segment's anatomical axes, A^T R(q) A: a
//   cone of half-angle swing_max about the direction the segment's twist axis had at rest
//   (relative to its parent), and a range of the twist about that axis.
// The cost is zero inside and grows quadratically outside: with s the stiffness (metres per
// radian) and a an angle, the residual is s * (a - max) above, s * (a - min) below, 0 between, so
// one degree beyond a limit weighs like s * 17.5 mm of marker error.

#include <array>
#include <memory>
#include <string>

#include <ceres/autodiff_cost_function.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/rotation/euler.h"
#include "core/rotation/swing_twist.h"

namespace hamilton {

struct IkJointLimit {
  enum class Kind { kEuler, kSwingTwist };
  Kind kind = Kind::kEuler;
  int segment = 0;  // index into Skeleton::segments (not the root)
  // The anatomical axes (columns) of the parent in the parent's frame (P) and of the segment in
  // the segment's frame (A): the Euler angles are those of P^T R(q) A, q the segment's joint
  // rotation; swing and twist those of A^T R(q) A (P is not used).
  Eigen::Matrix3d parent_axes = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  std::string sequence = "YXZ";  // intrinsic Tait-Bryan (core/rotation/euler.h)
  Eigen::Vector3d min_rad = Eigen::Vector3d::Constant(-M_PI);
  Eigen::Vector3d max_rad = Eigen::Vector3d::Constant(M_PI);
  // kSwingTwist: the twist axis (0 = x, 1 = y, 2 = z of the segment's anatomical axes), the cone's
  // half-angle in (0, pi] and the twist's range within [-pi, pi], radians.
  int twist_axis = 2;
  double swing_max_rad = M_PI;
  double twist_min_rad = -M_PI;
  double twist_max_rad = M_PI;

  // Empty when valid (kEuler: an intrinsic Tait-Bryan sequence, min <= max within [-pi, pi];
  // kSwingTwist: the ranges above; both: orthonormal axes), else what is wrong.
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

// The residual of a bounded angle: s (a - max) above, s (a - min) below, 0 between.
template <typename T>
T LimitExcess(const T& angle, double min_rad, double max_rad) {
  const T over = angle - T(max_rad);
  const T under = angle - T(min_rad);
  return over > T(0) ? over : under < T(0) ? under : T(0);
}

class JointLimitCost {
 public:
  JointLimitCost(double stiffness_m_per_rad, const IkJointLimit& limit)
      : stiffness_(stiffness_m_per_rad),
        limit_(limit),
        axes_(limit.kind == IkJointLimit::Kind::kEuler ? EulerSequence::Parse(limit.sequence).axes
                                                       : std::array<int, 3>{0, 1, 2}),
        segment_axes_(Eigen::Quaterniond(limit.axes).normalized()) {}

  // Residuals: kEuler, one per Euler angle; kSwingTwist, [swing, twist, 0].
  template <typename T>
  bool operator()(const T* rotation_ptr, T* residual) const {
    const Eigen::Quaternion<T> q =
        Eigen::Map<const Eigen::Quaternion<T>>(rotation_ptr).normalized();
    if (limit_.kind == IkJointLimit::Kind::kSwingTwist) {
      const Eigen::Quaternion<T> relative =
          segment_axes_.conjugate().cast<T>() * q * segment_axes_.cast<T>();
      T swing, twist;
      SwingTwistAngles(relative, limit_.twist_axis, &swing, &twist);
      residual[0] = T(stiffness_) * LimitExcess(swing, -1.0, limit_.swing_max_rad);
      residual[1] = T(stiffness_) * LimitExcess(twist, limit_.twist_min_rad, limit_.twist_max_rad);
      residual[2] = T(0);
      return true;
    }
    const Eigen::Matrix<T, 3, 1> angles = TaitBryanAngles<T>(
        limit_.parent_axes.transpose().cast<T>() * q.toRotationMatrix() * limit_.axes.cast<T>(),
        axes_);
    for (int c = 0; c < 3; ++c)
      residual[c] = T(stiffness_) * LimitExcess(angles[c], limit_.min_rad[c], limit_.max_rad[c]);
    return true;
  }

  static std::unique_ptr<ceres::CostFunction> Create(double stiffness_m_per_rad,
                                                     const IkJointLimit& limit) {
    return std::make_unique<ceres::AutoDiffCostFunction<JointLimitCost, 3, 4>>(
        new JointLimitCost(stiffness_m_per_rad, limit));
  }

  double stiffness() const { return stiffness_; }
  const IkJointLimit& limit() const { return limit_; }
  // The segment's anatomical axes as a unit quaternion (kSwingTwist).
  const Eigen::Quaterniond& segment_axes() const { return segment_axes_; }

 private:
  const double stiffness_;
  const IkJointLimit limit_;
  const std::array<int, 3> axes_;
  const Eigen::Quaterniond segment_axes_;
};

}  // namespace hamilton
