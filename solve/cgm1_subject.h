#pragma once
// A subject calibrated for the Conventional Gait Model 1.0 (Plug-in Gait): the measurements the
// model used (SI units) and what calibration computed from the static trial (hip centres in the
// pelvis frame, the static foot offsets). This is what direct kinematics needs besides markers.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hamilton {

struct Cgm1Side {
  // Measurements (metres, radians).
  double leg_length_m = 0.0;
  double asis_trochanter_m = 0.0;
  double knee_width_m = 0.0;
  double ankle_width_m = 0.0;
  double tibial_torsion_rad = 0.0;  // Vicon's sign convention (LeftTibialTorsion, ...)
  // The rotation offsets of the knee and ankle chords (LeftThighRotation, LeftShankRotation),
  // radians, Vicon's sign convention (the model turns the left side's by -1).
  double thigh_rotation_rad = 0.0;
  double shank_rotation_rad = 0.0;
  double shoulder_offset_m = 0.0;
  double elbow_width_m = 0.0;
  double wrist_width_m = 0.0;
  double hand_thickness_m = 0.0;
  bool flat_foot = false;
  double sole_delta_m = 0.0;

  // Computed by calibration from the static trial.
  Eigen::Vector3d hip_centre_in_pelvis = Eigen::Vector3d::Zero();  // pelvis frame, metres
  // Rotation from the uncorrected foot frame (toe -> ankle centre, the shank's flexion axis) to
  // the anatomical foot frame (toe -> heel): R_y(plantar flexion) R_x(rotation offset).
  Eigen::Matrix3d foot_offset = Eigen::Matrix3d::Identity();
  // The same two angles as Vicon reports them (LeftStaticPlantFlex, LeftStaticRotOff), radians.
  double static_plantar_flexion_rad = 0.0;
  double static_rotation_offset_rad = 0.0;
  // The ankle's ab/adduction offset (LeftAnkleAbAdd), radians, Vicon's signs: the angle, about
  // the shank's x axis at the static pose, from its y axis (the ankle's flexion axis) to the
  // direction from the ankle centre to the ankle marker (pyCGM2's getAbdAddAnkleJointOffset).
  // Zero by construction when the static ankle centre is the chord (the chord's right angle).
  double ankle_abadd_rad = 0.0;
};

struct Cgm1Subject {
  double marker_diameter_m = 0.014;
  double inter_asis_m = 0.0;
  double head_offset_rad = 0.0;  // Vicon's HeadOffset (head frame about its y axis); computed
  bool head_flat = false;        // the static head offset ignores head pitch when true
  Cgm1Side left, right;
  // Joint centres found by SCoRE from functional trials (solve/functional_centres.h), by the
  // model point's name: the centre in its parent segment's anatomical frame, metres. A point of
  // method `score` without an entry here is built by its fallback.
  std::map<std::string, Eigen::Vector3d> functional_centres;

  double marker_radius_m() const { return marker_diameter_m / 2.0; }
  const Cgm1Side& side(bool is_left) const { return is_left ? left : right; }
  Cgm1Side& side(bool is_left) { return is_left ? left : right; }
};

}  // namespace hamilton

namespace hamilton {

// A measurement of the subject by Vicon's name (LeftKneeWidth, RightTibialTorsion, ...), in SI
// units (metres, radians); nullopt for a name the model does not know. MarkerDiameter and
// InterAsisDistance are known too.
std::optional<double> Cgm1Parameter(const Cgm1Subject& subject, const std::string& name);

}  // namespace hamilton
