#include "core/rotation/swing_twist.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace hamilton {

SwingTwist DecomposeSwingTwist(const Eigen::Quaterniond& q_in, const Eigen::Vector3d& axis_in) {
  const double axis_norm = axis_in.norm();
  if (!(axis_norm > 0.0)) throw std::invalid_argument("DecomposeSwingTwist: the axis is zero");
  const Eigen::Vector3d a = axis_in / axis_norm;
  const Eigen::Quaterniond q = q_in.normalized();
  const double along = q.vec().dot(a);
  // |twist| before normalising; swing.w = this norm >= 0 (w^2 + (v.a)^2 over it).
  const double n = std::hypot(q.w(), along);
  SwingTwist out;
  if (n < 1e-150) {  // half turn about a perpendicular axis: any twist works, take none
    out.swing = q;   // w ~ 0 here
    return out;
  }
  const Eigen::Vector3d p = (along / n) * a;
  out.twist = Eigen::Quaterniond(q.w() / n, p.x(), p.y(), p.z());
  out.swing = (q * out.twist.conjugate()).normalized();
  // Signed twist angle 2 atan2(v.a, w), wrapped to (-pi, pi] (q and -q give the same).
  double angle = 2.0 * std::atan2(along, q.w());
  if (angle > std::numbers::pi) angle -= 2.0 * std::numbers::pi;
  if (angle <= -std::numbers::pi) angle += 2.0 * std::numbers::pi;
  out.twist_angle = angle;
  return out;
}

}  // namespace hamilton
