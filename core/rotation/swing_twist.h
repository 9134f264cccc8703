#pragma once
// Swing-twist decomposition: q = swing * twist, where twist is a rotation about a given axis and
// swing a rotation about an axis perpendicular to it. Composition applies twist first, so for a
// bone along `axis` in its own (child) frame, twist is the roll about the bone and swing tilts the
// bone's direction: q * axis = swing * axis.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

struct SwingTwist {
  Eigen::Quaterniond swing =
      Eigen::Quaterniond::Identity();  // w >= 0, axis perpendicular to `axis`
  Eigen::Quaterniond twist = Eigen::Quaterniond::Identity();  // rotation about `axis`
  double twist_angle = 0.0;  // radians, right-handed about `axis`, in (-pi, pi]
};

// `axis` in the frame q rotates from (q's "input" frame), any non-zero length (normalised here);
// q any non-zero norm (normalised here). swing * twist reproduces q exactly up to rounding, with
// the sign of q. twist = normalise(w + (v . a) a) for q = w + v. The decomposition is singular when
// q is a half turn about an axis perpendicular to `axis` (w = v . a = 0): then twist is the
// identity and swing = q. Throws std::invalid_argument for a zero axis.
SwingTwist DecomposeSwingTwist(const Eigen::Quaterniond& q, const Eigen::Vector3d& axis);

// The two angles of that decomposition about a coordinate axis (`axis` 0 = x, 1 = y, 2 = z of q's
// input frame), templated for Ceres's jets; q a unit quaternion (w, v). `swing` is the angle
// between the axis and its image q * axis, 2 atan2(sqrt(|v|^2 - v_a^2), sqrt(w^2 + v_a^2)), in
// [0, pi]; `twist` is DecomposeSwingTwist's twist_angle, 2 atan2(v_a, w) with w made >= 0 (so q and
// -q give the same angles), in (-pi, pi]; 0 at the singular half turn (w = v_a = 0). The swing's
// derivative is infinite at swing 0 and pi (a cost should use it only away from them).
template <typename T>
void SwingTwistAngles(const Eigen::Quaternion<T>& q, int axis, T* swing, T* twist) {
  using std::atan2;
  using std::sqrt;
  T w = q.w(), along = q.vec()[axis];
  if (w < T(0)) {
    w = -w;
    along = -along;
  }
  const T across2 = q.vec().squaredNorm() - along * along;
  const T twist_norm2 = w * w + along * along;
  *swing = T(2) * atan2(across2 > T(0) ? sqrt(across2) : T(0),
                        twist_norm2 > T(0) ? sqrt(twist_norm2) : T(0));
  *twist = twist_norm2 > T(0) ? T(2) * atan2(along, w) : T(0);
  if (*twist <= T(-M_PI)) *twist += T(2 * M_PI);
}

}  // namespace hamilton
