#include "solve/clinical_angles.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/rotation/conversions.h"
#include "core/rotation/euler.h"

namespace hamilton {

namespace {

const EulerSequence& Sequence(const std::string& text) {
  static thread_local std::map<std::string, EulerSequence> cache;
  auto it = cache.find(text);
  if (it == cache.end()) it = cache.emplace(text, EulerSequence::Parse(text)).first;
  return it->second;
}

}  // namespace

Eigen::Vector3d RelativeEuler(const Eigen::Matrix3d& proximal, const Eigen::Matrix3d& distal,
                              const std::string& sequence) {
  const Eigen::Quaterniond q = QuaternionFromRotationMatrix(proximal.transpose() * distal);
  return EulerFromQuaternion(q, Sequence(sequence));
}

namespace {

// `angles` shifted by whole turns per component toward `previous`, and the largest change left.
double ShiftToward(const Eigen::Vector3d& previous, Eigen::Vector3d* angles) {
  double distance = 0.0;
  for (int i = 0; i < 3; ++i) {
    (*angles)[i] += 360.0 * std::floor((previous[i] - (*angles)[i] + 180.0) / 360.0);
    distance = std::max(distance, std::abs(previous[i] - (*angles)[i]));
  }
  return distance;
}

}  // namespace

Eigen::Vector3d WrapAnglesNear(const Eigen::Vector3d& angles, const Eigen::Vector3d& previous) {
  Eigen::Vector3d a = angles;
  Eigen::Vector3d b(angles[0] + 180.0, -angles[1] + 180.0, angles[2] + 180.0);
  const double da = ShiftToward(previous, &a);
  const double db = ShiftToward(previous, &b);
  return db < da ? b : a;
}

Eigen::Vector3d ClinicalFromEuler(const Eigen::Vector3d& euler, const AngleDefinition& d) {
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i)
    out[i] = d.sign[i] * (euler[d.index[i]] * 180.0 / M_PI + d.offset_deg[i]);
  return out;
}

}  // namespace hamilton
