#include "solve/pig_geometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace hamilton {

namespace {

int AxisIndex(char c) {
  switch (c) {
    case 'X':
      return 0;
    case 'Y':
      return 1;
    case 'Z':
      return 2;
    default:
      return -1;
  }
}

}  // namespace

AxesOrder AxesOrder::Parse(const std::string& text) {
  std::string letters;
  bool negate = false;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == 'i' && letters.size() == 2 && !negate) {
      negate = true;
      continue;
    }
    letters += text[i];
  }
  if (letters.size() != 3) throw std::invalid_argument("axes order '" + text + "': not 3 axes");
  const int a = AxisIndex(letters[0]), b = AxisIndex(letters[1]), c = AxisIndex(letters[2]);
  if (a < 0 || b < 0 || c < 0 || a == b || b == c || a == c)
    throw std::invalid_argument("axes order '" + text + "': want a permutation of X, Y, Z");
  return AxesOrder{a, b, negate};
}

Eigen::Matrix3d AxesFromDirections(const Eigen::Vector3d& a1, const Eigen::Vector3d& v,
                                   const AxesOrder& order) {
  const Eigen::Vector3d first = a1.normalized();
  Eigen::Vector3d second = first.cross(v.normalized()).normalized();
  if (order.negate_second) second = -second;
  // The third axis completes a right-handed frame: with (first, second) cyclic (x->y, y->z,
  // z->x) it is first x second, otherwise second x first.
  const int third = 3 - order.first - order.second;
  const bool cyclic = (order.first + 1) % 3 == order.second;
  Eigen::Matrix3d axes;
  axes.col(order.first) = first;
  axes.col(order.second) = second;
  axes.col(third) = cyclic ? first.cross(second) : second.cross(first);
  return axes;
}

Eigen::Matrix3d AxesFromPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                               const Eigen::Vector3d& p3, const AxesOrder& order) {
  return AxesFromDirections(p2 - p1, p3 - p1, order);
}

namespace {

// The angle that selects the chord's centre among the circle's points (pig_geometry.h).
double ChordPlaneAngle(const Eigen::Vector3d& j, const Eigen::Vector3d& joint_marker,
                       const Eigen::Vector3d& top, const Eigen::Vector3d& stick) {
  const Eigen::Vector3d n = (top - j).normalized();
  const Eigen::Vector3d to_stick = stick - j, to_marker = joint_marker - j;
  const Eigen::Vector3d c = to_stick - n * n.dot(to_stick);
  const Eigen::Vector3d b = to_marker - n * n.dot(to_marker);
  return std::atan2(c.cross(b).dot(n), c.dot(b));
}

double Wrapped(double a) { return std::remainder(a, 2.0 * M_PI); }

// The circle of centres: |J - marker| = offset and (J - marker) . (J - top) = 0. Its point at
// phi = 0 is the unrotated chord's; phi grows towards -(X x T), the side Plug-in Gait turns a
// positive rotation to.
struct ChordCircle {
  Eigen::Vector3d centre, u, v;
  double radius = 0.0;
  Eigen::Vector3d At(double phi) const {
    return centre + radius * (std::cos(phi) * u + std::sin(phi) * v);
  }
};

// Newton's method on phi for the plane angle `target`, from `phi`; false when it does not
// converge (no point of the circle has that angle, or a flat spot).
bool SolveChordAngle(const ChordCircle& circle, const Eigen::Vector3d& joint_marker,
                     const Eigen::Vector3d& top, const Eigen::Vector3d& stick, double target,
                     double* phi) {
  constexpr double kStep = 1e-6, kTolerance = 1e-12, kMaxJump = 0.5;
  const auto angle = [&](double p) {
    return ChordPlaneAngle(circle.At(p), joint_marker, top, stick);
  };
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double residual = Wrapped(angle(*phi) - target);
    if (std::abs(residual) < kTolerance) return true;
    const double slope = Wrapped(angle(*phi + kStep) - angle(*phi - kStep)) / (2.0 * kStep);
    if (!(std::abs(slope) > 1e-9)) return false;
    *phi -= std::clamp(residual / slope, -kMaxJump, kMaxJump);
  }
  return false;
}

}  // namespace

// With X = top - joint and T = stick - joint, E is the unit in-plane normal of X pointing away
// from the wand (X x (X x T) = X (X.T) - T |X|^2). J = joint + a X + b E with a = h^2/|X|^2 and
// b = h sqrt(1 - h^2/|X|^2) has |J - joint| = h and (J - joint).(J - top) = 0: the closed form of
// the chord construction for a zero rotation offset (Vicon's VCM joint centre). A rotation turns
// J about X on the circle of such points until the plane angle is the rotation.
Eigen::Vector3d AbAddRotatedCentre(const Eigen::Vector3d& centre, const Eigen::Vector3d& top,
                                   const Eigen::Vector3d& joint_marker, double angle_rad) {
  if (angle_rad == 0.0) return centre;
  const Eigen::Vector3d z = (top - centre).normalized();
  const Eigen::Vector3d axis = z.cross((joint_marker - centre).normalized()).normalized();
  return joint_marker + Eigen::AngleAxisd(angle_rad, axis) * (centre - joint_marker);
}

Eigen::Vector3d ChordJointCentre(double offset_m, const Eigen::Vector3d& joint_marker,
                                 const Eigen::Vector3d& top, const Eigen::Vector3d& stick,
                                 double rotation_rad) {
  const Eigen::Vector3d x = top - joint_marker;
  const Eigen::Vector3d t = stick - joint_marker;
  const Eigen::Vector3d e = x.cross(x.cross(t)).normalized();
  const double x2 = x.squaredNorm();
  const double l = offset_m / x2;
  const double m = 1.0 - offset_m * l;
  if (m <= 0.0) return joint_marker + e * offset_m;
  const ChordCircle circle{joint_marker + x * (l * offset_m), e, -x.cross(t).normalized(),
                           std::sqrt(m) * offset_m};
  if (rotation_rad == 0.0) return circle.At(0.0);
  const int steps = std::max(1, static_cast<int>(std::ceil(std::abs(rotation_rad) / 0.1)));
  double phi = 0.0;
  for (int s = 1; s <= steps; ++s) {
    phi += rotation_rad / steps;
    if (!SolveChordAngle(circle, joint_marker, top, stick, rotation_rad * s / steps, &phi))
      return circle.At(rotation_rad);
  }
  return circle.At(phi);
}

Eigen::Vector3d DavisHipCentreInPelvis(const DavisHipInput& in, bool left) {
  constexpr double kTheta = 0.500000178813934;
  constexpr double kBeta = 0.314000427722931;
  const double c = in.mean_leg_length_m * 0.115 - 0.0153;
  const double at = in.asis_trochanter_distance_m + in.marker_radius_m;
  const double x = c * std::cos(kTheta) * std::sin(kBeta) - at * std::cos(kBeta);
  const double y = (left ? -1.0 : 1.0) * (c * std::sin(kTheta) - in.inter_asis_distance_m / 2.0);
  const double z = -c * std::cos(kTheta) * std::cos(kBeta) - at * std::sin(kBeta);
  return Eigen::Vector3d(x, y, z);
}

double AsisTrochanterFromLegLength(double leg_length_m) { return 0.1288 * leg_length_m - 0.04856; }

}  // namespace hamilton
