#pragma once
// Clinical joint angles as gait models report them: the rotation of a distal segment's frame
// relative to a proximal one (or to the progression frame), split into Euler angles of a sequence,
// then reordered, offset and signed per component (pyCGM2 calls this a clinical descriptor):
// out[i] = sign[i] * (euler[index[i]] + offset[i]), in degrees.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hamilton {

struct AngleDefinition {
  std::string name;      // "LHipAngles"
  std::string proximal;  // a segment, or "" for the progression (global) frame
  std::string distal;
  std::string sequence = "YXZ";  // intrinsic Euler sequence of R_proximal^T R_distal
  std::array<int, 3> index = {0, 1, 2};
  std::array<double, 3> sign = {1.0, 1.0, 1.0};
  std::array<double, 3> offset_deg = {0.0, 0.0, 0.0};
};

// The Euler angles (radians, sequence order; middle angle in [-pi/2, pi/2]) of
// proximal^T * distal.
Eigen::Vector3d RelativeEuler(const Eigen::Matrix3d& proximal, const Eigen::Matrix3d& distal,
                              const std::string& sequence);

// The clinical angles (degrees) of Euler angles `euler` (radians) under `definition`.
Eigen::Vector3d ClinicalFromEuler(const Eigen::Vector3d& euler, const AngleDefinition& definition);

// Continuity of clinical angles (degrees) across frames, as pyCGM2 does it: of `angles` shifted
// by whole turns toward `previous`, and of the other Euler solution (a0 + 180, -a1 + 180,
// a2 + 180) shifted likewise, the one whose largest component change is smaller. The first frame
// uses previous = 0.
Eigen::Vector3d WrapAnglesNear(const Eigen::Vector3d& angles, const Eigen::Vector3d& previous);

}  // namespace hamilton
