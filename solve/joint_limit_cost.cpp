#include "solve/joint_limit_cost.h"

#include <stdexcept>

namespace hamilton {

std::string IkJointLimit::Check() const {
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
  if (!(axes.transpose() * axes).isIdentity(1e-6) ||
      !(parent_axes.transpose() * parent_axes).isIdentity(1e-6))
    return "IkJointLimit::axes must be orthonormal";
  return "";
}

}  // namespace hamilton
