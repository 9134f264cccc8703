#include "core/rotation/interpolation.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/rotation/conversions.h"

namespace hamilton {
namespace {

void CheckKeys(const std::vector<double>& times, const std::vector<Eigen::Quaterniond>& keys) {
  if (times.size() != keys.size()) {
    throw std::invalid_argument("rotation keys: " + std::to_string(times.size()) + " times for " +
                                std::to_string(keys.size()) + " rotations");
  }
  if (keys.size() < 2) throw std::invalid_argument("rotation keys: need at least two keys");
  for (size_t i = 1; i < times.size(); ++i) {
    if (!(times[i] > times[i - 1])) {
      throw std::invalid_argument("rotation keys: times must increase strictly (key " +
                                  std::to_string(i) + ")");
    }
  }
}

// The segment i with times[i] <= t <= times[i + 1], and u in [0, 1] within it.
int FindSegment(const std::vector<double>& times, double t, double* u) {
  if (!(t >= times.front() && t <= times.back())) {
    throw std::out_of_range("rotation keys: time " + std::to_string(t) + " outside [" +
                            std::to_string(times.front()) + ", " + std::to_string(times.back()) +
                            "]");
  }
  const auto it = std::upper_bound(times.begin(), times.end(), t);
  const int i =
      std::min(static_cast<int>(it - times.begin()) - 1, static_cast<int>(times.size()) - 2);
  *u = (t - times[i]) / (times[i + 1] - times[i]);
  return i;
}

// Relative rotation vector from a to b, in a's frame.
Eigen::Vector3d RelativeLog(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return QuaternionLog(a.conjugate() * b);
}

}  // namespace

Eigen::Quaterniond Slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double t) {
  const Eigen::Quaterniond a = q0.normalized();
  return (a * QuaternionExp(t * RelativeLog(a, q1.normalized()))).normalized();
}

Eigen::Quaterniond SlerpKeys(const std::vector<double>& key_times,
                             const std::vector<Eigen::Quaterniond>& keys, double t) {
  CheckKeys(key_times, keys);
  double u = 0.0;
  const int i = FindSegment(key_times, t, &u);
  return Slerp(keys[i], keys[i + 1], u);
}

SquadSpline::SquadSpline(std::vector<double> key_times, std::vector<Eigen::Quaterniond> keys)
    : times_(std::move(key_times)), keys_(std::move(keys)) {
  CheckKeys(times_, keys_);
  for (auto& q : keys_) q.normalize();
  MakeHemisphereContinuous(&keys_);
  const int n = static_cast<int>(keys_.size());
  std::vector<Eigen::Vector3d> forward(n, Eigen::Vector3d::Zero()),
      backward(n, Eigen::Vector3d::Zero());
  for (int i = 0; i + 1 < n; ++i) forward[i] = RelativeLog(keys_[i], keys_[i + 1]);  // L+_i
  for (int i = 1; i < n; ++i) backward[i] = RelativeLog(keys_[i], keys_[i - 1]);     // L-_i
  omega_.assign(n, Eigen::Vector3d::Zero());
  for (int i = 0; i < n; ++i) {
    if (i == 0) {
      omega_[i] = forward[0] / (times_[1] - times_[0]);
    } else if (i == n - 1) {
      omega_[i] = -backward[i] / (times_[i] - times_[i - 1]);
    } else {
      const double h_prev = times_[i] - times_[i - 1], h_next = times_[i + 1] - times_[i];
      omega_[i] =
          (h_prev * forward[i] / h_next - h_next * backward[i] / h_prev) / (h_prev + h_next);
    }
  }
  a_.resize(n);
  b_.resize(n);
  for (int i = 0; i < n; ++i) {
    // Outgoing (segment i starts at key i): the curve leaves q_i with velocity h_i w_i per unit u.
    if (i + 1 < n) {
      const double h = times_[i + 1] - times_[i];
      a_[i] = keys_[i] * QuaternionExp(0.5 * (h * omega_[i] - forward[i]));
    }
    // Incoming (segment i - 1 ends at key i).
    if (i > 0) {
      const double h = times_[i] - times_[i - 1];
      b_[i] = keys_[i] * QuaternionExp(-0.5 * (h * omega_[i] + backward[i]));
    }
  }
}

Eigen::Quaterniond SquadSpline::Evaluate(double t) const {
  double u = 0.0;
  const int i = FindSegment(times_, t, &u);
  const Eigen::Quaterniond outer = Slerp(keys_[i], keys_[i + 1], u);
  const Eigen::Quaterniond inner = Slerp(a_[i], b_[i + 1], u);
  return Slerp(outer, inner, 2.0 * u * (1.0 - u));
}

}  // namespace hamilton
