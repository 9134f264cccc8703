#pragma once
// Euler angles in all 24 sequences (12 intrinsic, 12 extrinsic), both ways, with gimbal lock
// handled explicitly and a continuous unwrap for sequences of frames. Euler angles live only at the
// edges of the program (BVH channels, reports); everything inside uses unit quaternions
// (docs/rotations.md).
//
// Conventions (the same as scipy.spatial.transform.Rotation):
//  - "XYZ" (upper case) is intrinsic: rotate about x, then about the moved y, then about the twice
//    moved z, so R = Rx(a0) * Ry(a1) * Rz(a2). A BVH channel list "Zrotation Yrotation Xrotation"
//    is the intrinsic sequence "ZYX": R = Rz(a0) * Ry(a1) * Rx(a2).
//  - "xyz" (lower case) is extrinsic: rotate about the fixed x, then the fixed y, then the fixed z,
//    so R = Rz(a2) * Ry(a1) * Rx(a0). Hence "xyz" with (a, b, c) equals "ZYX" with (c, b, a).
//  - Rotations are active (they turn vectors, v' = R v), angles are in radians, right-handed.

#include <array>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

// Within this distance (radians) of a singular middle angle (+-pi/2 for Tait-Bryan, 0 or pi for
// proper Euler) a rotation is treated as gimbal locked. The rotation represented changes by at most
// about this angle when the lock rule below replaces the ill-determined split of the outer angles.
inline constexpr double kEulerGimbalLockTolerance = 1e-9;

struct EulerSequence {
  std::array<int, 3> axes;  // 0 = x, 1 = y, 2 = z
  bool intrinsic;  // scipy's convention: "ZYX" upper case = intrinsic, "zyx" lower case = extrinsic
  // Three letters of one case from {x, y, z}, no two neighbours equal ("XYZ", "zxz", ...).
  // Throws std::invalid_argument on a bad string.
  static EulerSequence Parse(const std::string& text);
  // The inverse of Parse: upper case letters when intrinsic, lower case when extrinsic.
  std::string ToString() const;
};

// True for the 12 proper Euler sequences (first axis == third axis, "ZXZ"), false for Tait-Bryan.
bool IsProperEuler(const EulerSequence& seq);

// The unit quaternion of Euler `angles` (radians, in the order of the sequence's axes).
// Intrinsic "ZYX" means R = Rz(a0)*Ry(a1)*Rx(a2); extrinsic "zyx" means R = Rx(a2)*Ry(a1)*Rz(a0).
Eigen::Quaterniond QuaternionFromEuler(const Eigen::Vector3d& angles, const EulerSequence& seq);

// The Euler angles (radians, in the order of the sequence's axes) of the rotation `q` (any non-zero
// norm; q and -q give the same angles). Angles in (-pi, pi] (middle angle in [-pi/2, pi/2] for
// Tait-Bryan, [0, pi] for proper Euler). At gimbal lock (middle angle within
// kEulerGimbalLockTolerance of +-pi/2, resp. 0 or pi) the third angle is set to 0 and the whole
// rotation about the first and third axes goes into the first angle, as scipy does.
Eigen::Vector3d EulerFromQuaternion(const Eigen::Quaterniond& q, const EulerSequence& seq);

// The equivalent triplet closest to `previous` (continuous unwrap across frames, no +-180 degree
// jumps; may leave (-pi, pi]). Among both solutions (Tait-Bryan (a0 + pi, pi - a1, a2 + pi), proper
// Euler (a0 + pi, -a1, a2 + pi)) and every 2*pi shift of each angle it returns the one with the
// smallest Euclidean distance to `previous`. At gimbal lock only one combination a0 +- a2 is
// determined; it is split so that the change from `previous` is shared equally by a0 and a2.
Eigen::Vector3d EulerFromQuaternionNear(const Eigen::Quaterniond& q, const EulerSequence& seq,
                                        const Eigen::Vector3d& previous);

}  // namespace hamilton
