#include "core/rotation/averaging.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

namespace hamilton {

RotationAverage AverageRotations(const std::vector<Eigen::Quaterniond>& rotations,
                                 const std::vector<double>& weights) {
  if (rotations.empty()) throw std::invalid_argument("AverageRotations: no rotations");
  if (!weights.empty() && weights.size() != rotations.size()) {
    throw std::invalid_argument("AverageRotations: " + std::to_string(weights.size()) +
                                " weights for " + std::to_string(rotations.size()) + " rotations");
  }
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  double total = 0.0;
  size_t heaviest = 0;
  for (size_t i = 0; i < rotations.size(); ++i) {
    const double w = weights.empty() ? 1.0 : weights[i];
    if (!(w >= 0.0) || !std::isfinite(w)) {
      throw std::invalid_argument("AverageRotations: weight " + std::to_string(i) +
                                  " is negative or not finite");
    }
    if (w > (weights.empty() ? 1.0 : weights[heaviest])) heaviest = i;
    const Eigen::Vector4d q = rotations[i].coeffs().normalized();
    M.noalias() += w * q * q.transpose();
    total += w;
  }
  if (!(total > 0.0)) throw std::invalid_argument("AverageRotations: the weights sum to zero");
  M /= total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(M);  // eigenvalues ascending
  RotationAverage out;
  Eigen::Vector4d v = solver.eigenvectors().col(3).normalized();
  if (v.dot(rotations[heaviest].coeffs()) < 0.0) v = -v;
  out.mean.coeffs() = v;  // Eigen's coeffs() order is (x, y, z, w), the same as q above
  out.largest_eigenvalue = solver.eigenvalues()[3];
  out.eigenvalue_gap = solver.eigenvalues()[3] - solver.eigenvalues()[2];
  return out;
}

}  // namespace hamilton
