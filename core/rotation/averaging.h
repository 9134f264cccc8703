#pragma once
// The weighted average of rotations by Markley's eigenvector method (Markley, Cheng, Crassidis,
// Oshman, "Averaging Quaternions", J. Guidance, Control, and Dynamics 30(4), 2007): the unit
// eigenvector of the largest eigenvalue of M = sum_i w_i q_i q_i^T (4x4). It minimises the weighted
// sum of squared Frobenius (chordal) distances sum_i w_i |R(q) - R(q_i)|_F^2, is insensitive to the
// sign of each q_i (q_i q_i^T is), and needs no iteration or starting point.

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace hamilton {

struct RotationAverage {
  Eigen::Quaterniond mean = Eigen::Quaterniond::Identity();  // unit, in the hemisphere of the
                                                             // heaviest input
  // Largest and second largest eigenvalues of M / sum w. When they are (nearly) equal the mean is
  // not unique (e.g. two rotations pi apart with equal weight); a gap near 0 says so.
  double largest_eigenvalue = 0.0;
  double eigenvalue_gap = 0.0;
};

// `weights` empty means equal weights; otherwise one non-negative weight per rotation, not all
// zero. Inputs need not be unit (each is normalised first). Throws std::invalid_argument on an
// empty input, a size mismatch, a negative or non-finite weight, or weights that sum to zero.
RotationAverage AverageRotations(const std::vector<Eigen::Quaterniond>& rotations,
                                 const std::vector<double>& weights = {});

}  // namespace hamilton
