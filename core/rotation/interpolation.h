#pragma once
// Interpolation of rotations: slerp between two, piecewise slerp through keys, and a C1 spline
// through keys (Shoemake's squad, extended to non-uniform key times). See docs/rotations.md for
// why squad and not a cumulative B-spline: squad passes through the keys, which is what resampling
// a BVH or a joints.csv at other frame times needs, and it is exact for uniform rotation about a
// fixed axis. Times are in seconds or frames, any unit, as long as it is the same for keys and
// queries.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

// Spherical linear interpolation along the shorter arc: q0 * exp(t * log(q0^-1 q1)), renormalised.
// t = 0 gives q0, t = 1 gives q1 or -q1 (the one in q0's hemisphere); t outside [0, 1]
// extrapolates. The rotation angle grows linearly in t (constant angular speed). Computed through
// the stable log / exp of conversions.h, so it is exact to rounding when q0 ~ q1 (no 0/0) and when
// the rotations are nearly pi apart (then the arc is the one through log's axis).
Eigen::Quaterniond Slerp(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1, double t);

// Piecewise slerp through keys at strictly increasing `key_times`, each segment along its
// shorter arc (scipy.spatial.transform.Slerp). Throws std::invalid_argument for fewer than two
// keys, sizes that differ or times that do not increase; std::out_of_range for t outside
// [key_times.front(), key_times.back()].
Eigen::Quaterniond SlerpKeys(const std::vector<double>& key_times,
                             const std::vector<Eigen::Quaterniond>& keys, double t);

// A C1 rotation spline through keys: Shoemake's squad,
//   S_i(u) = slerp(slerp(q_i, q_i+1, u), slerp(a_i, b_i+1, u), 2u(1 - u)),  u = (t - t_i) / h_i,
// with the inner control points chosen from a body angular velocity w_i at each key,
//   a_i = q_i exp((h_i w_i - L+_i) / 2),  b_i = q_i exp(-(h_i-1 w_i + L-_i) / 2),
//   L+_i = log(q_i^-1 q_i+1), L-_i = log(q_i^-1 q_i-1)  (rotation vectors),
// so that the spline's angular velocity is w_i on both sides of key i (C1 in time, also for
// non-uniform times). w_i is the non-uniform central difference
//   w_i = (h_i-1 L+_i / h_i - h_i L-_i / h_i-1) / (h_i-1 + h_i),
// and one-sided at the first and last key. For uniform times this is exactly Shoemake's
// s_i = q_i exp(-(L+_i + L-_i) / 4). The keys are first made hemisphere-continuous.
class SquadSpline {
 public:
  // Same requirements as SlerpKeys (throws std::invalid_argument).
  SquadSpline(std::vector<double> key_times, std::vector<Eigen::Quaterniond> keys);

  // The rotation at time t in [front, back] of the key times (std::out_of_range otherwise).
  // At a key time it returns that key (up to sign).
  Eigen::Quaterniond Evaluate(double t) const;
  // The body angular velocity chosen at key i (rad per unit of time, in the key's own frame).
  const Eigen::Vector3d& KeyAngularVelocity(int i) const { return omega_[i]; }

  const std::vector<double>& key_times() const { return times_; }
  const std::vector<Eigen::Quaterniond>& keys() const { return keys_; }

 private:
  std::vector<double> times_;
  std::vector<Eigen::Quaterniond> keys_;  // hemisphere-continuous
  std::vector<Eigen::Vector3d> omega_;    // body angular velocity at each key
  std::vector<Eigen::Quaterniond> a_;     // outgoing control point of each key (segment start)
  std::vector<Eigen::Quaterniond> b_;     // incoming control point of each key (segment end)
};

}  // namespace hamilton
