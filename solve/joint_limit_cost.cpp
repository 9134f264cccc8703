#include "solve/joint_limit_cost.h"

#include <stdexcept>

namespace hamilton {

std::string IkJointLimit::Check() const {
  if (!(axes.transpose() * axes).isIdentity(1e-6) ||
      !(parent_axes.transpose() * parent_axes).isIdentity(1e-6))
    return "IkJointLimit::axes must be orthonormal";
  if (kind == Kind::kSwingTwist) {
    if (twist_axis < 0 || twist_axis > 2) return "IkJointLimit::twist_axis must be 0, 1 or 2";
    if (!(swing_max_rad > 0.0 && swing_max_rad <= M_PI))
      return "IkJointLimit::swing_max_rad must be in (0, pi]";
    if (!(twist_min_rad <= twist_max_rad) || twist_min_rad < -M_PI || twist_max_rad > M_PI)
      return "IkJointLimit: want -pi <= twist_min_rad <= twist_max_rad <= pi";
    return "";
  }
  EulerSequence seq;
  try {
    seq = EulerSequence::Parse(sequence);
  } catch (const std::invalid_argument& e) {
    return std::string("IkJointLimit::sequence: ") + e.what();
  }
  if (!seq.intrinsic || IsProperEuler(seq))
    return "IkJointLimit::sequence must be intrinsic Tait-Bryan (upper case, three axes)";
  for (int c = 0; c < 3; ++c)
    if (!(min_rad[c] <= max_rad[c]) || min_rad[c] < -M_PI || max_rad[c] > M_PI)
      return "IkJointLimit: want -pi <= min <= max <= pi";
  return "";
}

}  // namespace hamilton
