#pragma once
// Swing-twist decomposition: q = swing * twist, where twist is a rotation about a given axis and
// swing a rotation about an axis perpendicular to it. Composition applies twist first, so for a
// bone along `axis` in its own (child) frame, twist is the roll about the bone and swing tilts the
// bone's direction: q * axis = swing * axis.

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

}  // namespace hamilton
