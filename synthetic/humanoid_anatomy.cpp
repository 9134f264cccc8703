#include "synthetic/humanoid_anatomy.h"

#include <Eigen/Geometry>

namespace hamilton {

namespace {

// Harrington et al. (2007), pelvis width and depth only, in millimetres of the pelvis frame
// (mid-ASIS origin; lateral along the ASIS line, anterior in the plane of the ASIS and mid-PSIS).
Eigen::Vector3d HarringtonHip(const NamedPoints& m, double side_sign) {
  const Eigen::Vector3d asis_l = m.at("LASI"), asis_r = m.at("RASI");
  const Eigen::Vector3d origin = 0.5 * (asis_l + asis_r);
  const Eigen::Vector3d psis_mid = 0.5 * (m.at("LPSI") + m.at("RPSI"));
  const Eigen::Vector3d lateral_axis = (asis_r - asis_l).normalized();  // towards the right
  Eigen::Vector3d forward = origin - psis_mid;
  const double depth = forward.norm();
  forward -= lateral_axis * lateral_axis.dot(forward);
  forward.normalize();
  const Eigen::Vector3d up = lateral_axis.cross(forward);
  const double width = (asis_r - asis_l).norm();
  const double lateral = 0.33 * width + 0.0073;
  const double anterior = -0.24 * depth - 0.0099;
  const double superior = -0.30 * width - 0.0109;
  return origin + side_sign * lateral * lateral_axis + anterior * forward + superior * up;
}

Eigen::Vector3d Mean(const NamedPoints& m, std::initializer_list<const char*> names) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const char* n : names) sum += m.at(n);
  return sum / static_cast<double>(names.size());
}

}  // namespace

void PlaceMedialMarkers(const NamedPoints& joints, NamedPoints* markers) {
  for (const char side : {'L', 'R'}) {
    const std::string s(1, side), seg = side == 'L' ? "_l" : "_r";
    NamedPoints& m = *markers;
    m[s + "KNM"] = 2.0 * joints.at("shank" + seg) - m.at(s + "KNE");
    m[s + "MED"] = 2.0 * joints.at("foot" + seg) - m.at(s + "ANK");
  }
}

void PlaceJointsFromMarkers(const NamedPoints& m, double scale, NamedPoints* joints) {
  NamedPoints& j = *joints;
  const Eigen::Vector3d down = -Eigen::Vector3d::UnitZ();
  j["thigh_l"] = HarringtonHip(m, -1.0);
  j["thigh_r"] = HarringtonHip(m, 1.0);
  j["pelvis"] = Mean(m, {"LASI", "RASI", "LPSI", "RPSI"});
  j["thorax"] = Mean(m, {"C7", "T10", "CLAV", "STRN"});
  j["spine_lower"] = j["pelvis"] + (j["thorax"] - j["pelvis"]) / 3.0;
  j["spine_upper"] = j["pelvis"] + 2.0 * (j["thorax"] - j["pelvis"]) / 3.0;
  j["neck"] = Mean(m, {"C7", "CLAV"});
  j["head"] = 0.5 * (j["neck"] + Mean(m, {"LFHD", "RFHD", "LBHD", "RBHD"}));
  for (const char side : {'L', 'R'}) {
    const std::string s(1, side), seg = side == 'L' ? "_l" : "_r";
    j["clavicle" + seg] = j["neck"] + 0.1 * (m.at(s + "SHO") - j["neck"]);
    j["upperarm" + seg] = m.at(s + "SHO") + kShoulderDropM * scale * down;
    j["forearm" + seg] = m.at(s + "ELB") + kElbowDropM * scale * down;
    j["hand" + seg] = Mean(m, {side == 'L' ? "LWRA" : "RWRA", side == 'L' ? "LWRB" : "RWRB"});
    j["toes" + seg] = m.at(s + "TOE") + kToeDepthM * down;
  }
}

}  // namespace hamilton
