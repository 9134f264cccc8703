#include "core/rotation/conversions.h"

#include <cmath>
#include <stdexcept>

#include "core/rotation/quaternion.h"

namespace hamilton {

Eigen::Quaterniond QuaternionFromAxisAngle(const Eigen::Vector3d& axis, double angle) {
  const double n = axis.norm();
  if (!(n > 0.0)) throw std::invalid_argument("QuaternionFromAxisAngle: the axis is zero");
  const Eigen::Vector3d v = (std::sin(0.5 * angle) / n) * axis;
  return Eigen::Quaterniond(std::cos(0.5 * angle), v.x(), v.y(), v.z());
}

AxisAngle AxisAngleFromQuaternion(const Eigen::Quaterniond& q) {
  const Eigen::Vector3d rotvec = QuaternionLog(q);
  const double angle = rotvec.norm();
  AxisAngle out;
  out.angle = angle;
  if (angle > 0.0) out.axis = rotvec / angle;
  return out;
}

Eigen::Matrix3d RotationMatrixFromQuaternion(const Eigen::Quaterniond& q_in) {
  const Eigen::Quaterniond q = q_in.normalized();
  const double a = q.w(), b = q.x(), c = q.y(), d = q.z();
  Eigen::Matrix3d R;
  R << a * a + b * b - c * c - d * d, 2.0 * (b * c - a * d), 2.0 * (b * d + a * c),  //
      2.0 * (b * c + a * d), a * a - b * b + c * c - d * d, 2.0 * (c * d - a * b),   //
      2.0 * (b * d - a * c), 2.0 * (c * d + a * b), a * a - b * b - c * c + d * d;
  return R;
}

Eigen::Quaterniond QuaternionFromRotationMatrix(const Eigen::Matrix3d& R) {
  // From the matrix above: 4w^2 = 1 + tr, 4x^2 = 1 + 2 R00 - tr, ..., and the off-diagonal sums
  // and differences give 4wx = R21 - R12, 4xy = R01 + R10, and so on. The largest of
  // (tr, R00, R11, R22) picks the largest component, which is at least 1/2.
  const double tr = R.trace();
  double w, x, y, z;
  if (tr >= R(0, 0) && tr >= R(1, 1) && tr >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + tr);  // 4w
    w = 0.25 * s, x = (R(2, 1) - R(1, 2)) / s, y = (R(0, 2) - R(2, 0)) / s,
    z = (R(1, 0) - R(0, 1)) / s;
  } else if (R(0, 0) >= R(1, 1) && R(0, 0) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * R(0, 0) - tr);  // 4x
    w = (R(2, 1) - R(1, 2)) / s, x = 0.25 * s, y = (R(0, 1) + R(1, 0)) / s,
    z = (R(0, 2) + R(2, 0)) / s;
  } else if (R(1, 1) >= R(2, 2)) {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * R(1, 1) - tr);  // 4y
    w = (R(0, 2) - R(2, 0)) / s, x = (R(0, 1) + R(1, 0)) / s, y = 0.25 * s,
    z = (R(1, 2) + R(2, 1)) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + 2.0 * R(2, 2) - tr);  // 4z
    w = (R(1, 0) - R(0, 1)) / s, x = (R(0, 2) + R(2, 0)) / s, y = (R(1, 2) + R(2, 1)) / s,
    z = 0.25 * s;
  }
  Eigen::Quaterniond q(w, x, y, z);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Vector3d RotateVector(const Eigen::Quaterniond& q, const Eigen::Vector3d& v) {
  const Quaternion p = Quaternion::FromEigen(q);
  return (p * Quaternion::Pure(v) * Inverse(p)).Vec();
}

Eigen::Quaterniond QuaternionExp(const Eigen::Vector3d& rotvec) {
  const double theta = rotvec.norm();
  // sin(theta/2)/theta = 1/2 - theta^2/48 + theta^4/3840 - ...; the next term, theta^6/645120, is
  // below 1e-29 for theta < 1e-4.
  const double t2 = theta * theta;
  const double k =
      theta < 1e-4 ? 0.5 - t2 / 48.0 + t2 * t2 / 3840.0 : std::sin(0.5 * theta) / theta;
  const Eigen::Vector3d v = k * rotvec;
  return Eigen::Quaterniond(std::cos(0.5 * theta), v.x(), v.y(), v.z()).normalized();
}

Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double n = v.norm();
  // theta / n = 2 atan2(n, w) / n; below n = 1e-8 its series 2/w (1 - n^2 / (3 w^2)) is exact to
  // rounding (the next term is ~n^4) and avoids 0/0.
  const double w = q.w();
  const double k =
      n < 1e-8 ? (2.0 / w) * (1.0 - n * n / (3.0 * w * w)) : 2.0 * std::atan2(n, w) / n;
  return k * v;
}

double AngularDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.normalized().conjugate() * b.normalized();
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

Eigen::Quaterniond InHemisphereOf(const Eigen::Quaterniond& q,
                                  const Eigen::Quaterniond& reference) {
  if (q.coeffs().dot(reference.coeffs()) >= 0.0) return q;
  return Eigen::Quaterniond(-q.w(), -q.x(), -q.y(), -q.z());
}

void MakeHemisphereContinuous(std::vector<Eigen::Quaterniond>* sequence) {
  for (size_t t = 1; t < sequence->size(); ++t) {
    (*sequence)[t] = InHemisphereOf((*sequence)[t], (*sequence)[t - 1]);
  }
}

}  // namespace hamilton
