#pragma once
// A rigid transform b_from_a: x_b = rotation * x_a + translation. Unit quaternion, Hamilton
// convention (Eigen::Quaterniond), metres. Naming rule: `cam_from_world`, `world_from_segment`,
// `point_in_world`.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

struct Rigid3d {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Rigid3d() = default;
  Rigid3d(const Eigen::Quaterniond& q, const Eigen::Vector3d& t) : rotation(q), translation(t) {}

  Eigen::Vector3d operator*(const Eigen::Vector3d& point) const {
    return rotation * point + translation;
  }
  // (c_from_b * b_from_a) = c_from_a
  Rigid3d operator*(const Rigid3d& b_from_a) const {
    return Rigid3d(rotation * b_from_a.rotation, rotation * b_from_a.translation + translation);
  }
  Rigid3d Inverse() const {
    const Eigen::Quaterniond inv = rotation.conjugate();
    return Rigid3d(inv, -(inv * translation));
  }
  Eigen::Matrix3d RotationMatrix() const { return rotation.toRotationMatrix(); }
  // The origin of frame `a` expressed in frame `b`'s inverse, i.e. for cam_from_world the camera
  // centre in world coordinates.
  Eigen::Vector3d InverseTranslation() const { return -(rotation.conjugate() * translation); }
};

// [v]_x, the matrix of v x (.): Skew(v) * w == v.cross(w).
inline Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// The essential matrix of a relative pose, [t]_x R: x_b^T E x_a = 0 for the normalised image
// points x_a, x_b of one world point in cameras a and b.
inline Eigen::Matrix3d EssentialMatrix(const Rigid3d& b_from_a) {
  return Skew(b_from_a.translation) * b_from_a.RotationMatrix();
}

}  // namespace hamilton
