#include "solve/pig_geometry.h"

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

// With X = top - joint and T = stick - joint, E is the unit in-plane normal of X pointing away
// from the wand (X x (X x T) = X (X.T) - T |X|^2). J = joint + a X + b E with a = h^2/|X|^2 and
// b = h sqrt(1 - h^2/|X|^2) has |J - joint| = h and (J - joint).(J - top) = 0: the closed form of
// the chord construction for a zero rotation offset (Vicon's VCM joint centre).
Eigen::Vector3d ChordJointCentre(double offset_m, const Eigen::Vector3d& joint_marker,
                                 const Eigen::Vector3d& top, const Eigen::Vector3d& stick) {
  const Eigen::Vector3d x = top - joint_marker;
  const Eigen::Vector3d t = stick - joint_marker;
  const Eigen::Vector3d e = x.cross(x.cross(t)).normalized();
  const double x2 = x.squaredNorm();
  const double l = offset_m / x2;
  const double m = 1.0 - offset_m * l;
  if (m <= 0.0) return joint_marker + e * offset_m;
  return joint_marker + x * (l * offset_m) + e * (std::sqrt(m) * offset_m);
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
