#include "solve/cgm1_subject.h"

namespace hamilton {

std::optional<double> Cgm1Parameter(const Cgm1Subject& subject, const std::string& name) {
  if (name == "MarkerDiameter") return subject.marker_diameter_m;
  if (name == "InterAsisDistance") return subject.inter_asis_m;
  const bool left = name.rfind("Left", 0) == 0;
  const bool right = name.rfind("Right", 0) == 0;
  if (!left && !right) return std::nullopt;
  const Cgm1Side& s = subject.side(left);
  const std::string key = name.substr(left ? 4 : 5);
  if (key == "LegLength") return s.leg_length_m;
  if (key == "AsisTrocanterDistance") return s.asis_trochanter_m;
  if (key == "KneeWidth") return s.knee_width_m;
  if (key == "AnkleWidth") return s.ankle_width_m;
  if (key == "TibialTorsion") return s.tibial_torsion_rad;
  if (key == "ThighRotation") return s.thigh_rotation_rad;
  if (key == "ShankRotation") return s.shank_rotation_rad;
  if (key == "AnkleAbAdd") return s.ankle_abadd_rad;
  if (key == "ShoulderOffset") return s.shoulder_offset_m;
  if (key == "ElbowWidth") return s.elbow_width_m;
  if (key == "WristWidth") return s.wrist_width_m;
  if (key == "HandThickness") return s.hand_thickness_m;
  return std::nullopt;
}

}  // namespace hamilton
