#pragma once
// The geometric constructions of the Conventional Gait Model (Plug-in Gait): segment axes from
// three points, Kadaba's chord joint centre, the Davis hip regression. Metres, world frame (or
// any frame the points share); see docs/models.md for the definitions and their sources (Davis
// 1991, Kadaba 1990, pyCGM2's documentation).

#include <string>

#include <Eigen/Core>

namespace hamilton {

// A segment's axes and origin: columns of `axes` are the unit x, y, z axes in the world frame, so
// point_in_world = axes * point_in_segment + origin.
struct SegmentFrame {
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

// How axes are built from a primary direction a1 and a secondary one a2 (both unit, a2 normal to
// a1), as a three-letter order with an optional 'i': "ZXiY" means z = a1, x = -a2, and y completes
// a right-handed frame. The letters are a permutation of X, Y, Z; 'i' may only follow the second.
struct AxesOrder {
  int first = 2;   // axis index (0 = x, 1 = y, 2 = z) that a1 becomes
  int second = 0;  // axis index that (+-)a2 becomes
  bool negate_second = false;
  // Throws std::invalid_argument on a malformed order.
  static AxesOrder Parse(const std::string& text);
};

// Axes from three points: a1 = (p2 - p1) normalised, a2 = a1 x (p3 - p1) normalised, then `order`.
// The axes are NaN when the points are collinear or coincide.
Eigen::Matrix3d AxesFromPoints(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                               const Eigen::Vector3d& p3, const AxesOrder& order);
// The same with a direction `v` instead of p3 - p1 (a2 = a1 x v normalised).
Eigen::Matrix3d AxesFromDirections(const Eigen::Vector3d& a1, const Eigen::Vector3d& v,
                                   const AxesOrder& order);

// Kadaba's chord construction (Plug-in Gait's knee and ankle centres): the point J at distance
// `offset_m` from `joint_marker`, such that (J - joint_marker) is normal to (J - top), `top` being
// the proximal joint centre. These J form a circle about the line top - joint_marker; which one is
// chosen by `rotation_rad` (Plug-in Gait's thigh and shank rotation offsets, with the side's sign):
// the signed angle, about the bone axis n = unit(top - J), from the projection of (stick - J) to
// the projection of (joint_marker - J) on the plane normal to n (positive counter-clockwise about
// n), `stick` being the wand marker. At rotation 0 J is in the plane of joint_marker, top and
// stick, on the side away from the wand (the closed form); otherwise it is found on the circle by
// Newton's method continued from the unrotated J in steps of at most 0.1 rad (about 1e-12 rad from
// the asked angle). When no point of the circle has the asked angle (a wand closer to the bone axis
// than the circle's radius and a large rotation), the circle point turned by rotation_rad from the
// unrotated one. For offset >= |top - joint_marker| the centre is taken at offset along the
// in-plane normal, unrotated. offset = (joint width + marker diameter) / 2. Metres, radians.
Eigen::Vector3d ChordJointCentre(double offset_m, const Eigen::Vector3d& joint_marker,
                                 const Eigen::Vector3d& top, const Eigen::Vector3d& stick,
                                 double rotation_rad = 0.0);

// Plug-in Gait's ankle ab/adduction offset applied to a joint centre J of the chord (pyCGM2 cgm.py
// _rotateAjc): J turned by angle_rad about the axis through joint_marker along unit(top - J) x
// unit(joint_marker - J) (normal to the plane of the bone axis and the marker), so that
// |J - joint_marker| is kept. The identity at angle 0. Metres, radians.
Eigen::Vector3d AbAddRotatedCentre(const Eigen::Vector3d& centre, const Eigen::Vector3d& top,
                                   const Eigen::Vector3d& joint_marker, double angle_rad);

// Subject values of the Davis (1991) hip regression, metres.
struct DavisHipInput {
  double mean_leg_length_m = 0.0;           // mean of left and right leg lengths
  double asis_trochanter_distance_m = 0.0;  // of this side
  double inter_asis_distance_m = 0.0;
  double marker_radius_m = 0.0;
};
// The hip joint centre in the pelvis frame (x anterior, y left, z up, origin between the ASIS),
// with Vicon's constants (theta = 0.500000178813934 rad, beta = 0.314000427722931 rad). `left`
// selects the side (+y for the left hip).
Eigen::Vector3d DavisHipCentreInPelvis(const DavisHipInput& input, bool left);

// Plug-in Gait's regression of the ASIS-to-greater-trochanter distance from the leg length
// (0.1288 L - 48.56 mm), metres.
double AsisTrochanterFromLegLength(double leg_length_m);

}  // namespace hamilton
