#pragma once
// Unit quaternions and the other representations of a rotation: axis-angle, rotation matrix,
// rotation vector (log / exp), plus applying a rotation to a vector and keeping a time series in
// one hemisphere. Hamilton's convention: active rotations, v' = q v q^-1 = R v; composition
// q2 * q1 applies q1 first. Angles in radians. q and -q are the same rotation; functions returning
// a quaternion say which sign they pick.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

struct AxisAngle {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // unit
  double angle = 0.0;                               // radians
};

// q = cos(angle/2) + sin(angle/2) (u_x i + u_y j + u_z k) with u = axis / |axis|: the rotation by
// `angle` (right-handed) about `axis`. Throws std::invalid_argument for a zero axis.
Eigen::Quaterniond QuaternionFromAxisAngle(const Eigen::Vector3d& axis, double angle);
// The axis-angle of q (any non-zero norm) with angle in [0, pi]. For the identity the axis is x.
AxisAngle AxisAngleFromQuaternion(const Eigen::Quaterniond& q);

// The rotation matrix of q = a + b i + c j + d k (normalised first; any non-zero norm):
//   [a2+b2-c2-d2   2(bc-ad)      2(bd+ac)   ]
//   [2(bc+ad)      a2-b2+c2-d2   2(cd-ab)   ]
//   [2(bd-ac)      2(cd+ab)      a2-b2-c2+d2]
// so that R v = q v q^-1. q and -q give the same matrix.
Eigen::Matrix3d RotationMatrixFromQuaternion(const Eigen::Quaterniond& q);
// The unit quaternion (w >= 0) of a rotation matrix, by Shepperd's method as Markley writes it:
// of the four candidates (w, x, y, z each computed from the diagonal) the one with the largest
// magnitude is taken first, so no division is by a small number, at any angle including pi.
// R must be a rotation (orthonormal, det +1) to rounding; a slightly perturbed R gives the
// normalised estimate, not the nearest rotation.
Eigen::Quaterniond QuaternionFromRotationMatrix(const Eigen::Matrix3d& R);

// q v q^-1 computed with the quaternion product (q may have any non-zero norm: the sandwich with
// the inverse cancels the scale). Equals RotationMatrixFromQuaternion(q) * v.
Eigen::Vector3d RotateVector(const Eigen::Quaterniond& q, const Eigen::Vector3d& v);

// exp: the unit quaternion of a rotation vector (axis times angle, radians), with a Taylor series
// for sin(theta/2)/theta below 1e-4 rad so that it is exact to rounding down to 0.
// For |rotvec| = theta the result has w = cos(theta/2) (negative when theta > pi).
Eigen::Quaterniond QuaternionExp(const Eigen::Vector3d& rotvec);
// log: the rotation vector (angle in [0, pi]) of q (any non-zero norm; q and -q give the same
// vector). Uses theta = 2 atan2(|v|, |w|), accurate at every angle: near 0 (no acos of ~1) and near
// pi (no division by a small sin). At exactly pi the sign of the axis follows q's vector part.
Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q);

// The geodesic angle between two rotations, in [0, pi] radians (the angle of a^-1 b).
double AngularDistance(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// q or -q, whichever has a non-negative dot product with `reference`.
Eigen::Quaterniond InHemisphereOf(const Eigen::Quaterniond& q, const Eigen::Quaterniond& reference);
// Flips signs along a time series so that q_t . q_{t-1} >= 0 for every t (q_0 is kept), which makes
// interpolation and filtering take the short way. The rotations are unchanged.
void MakeHemisphereContinuous(std::vector<Eigen::Quaterniond>* sequence);

}  // namespace hamilton
