#include "core/rigid_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "core/error.h"

namespace hamilton {

std::string RigidFitOptions::Check() const {
  for (const double w : weights)
    if (!(std::isfinite(w) && w >= 0.0)) return "weights must be finite and non-negative";
  if (!(min_spread_m >= 0.0)) return "min_spread_m must not be negative";
  if (!(min_spread_ratio >= 0.0 && min_spread_ratio <= 1.0))
    return "min_spread_ratio must be in [0, 1]";
  return "";
}

std::optional<Rigid3d> FitRigid(const std::vector<Eigen::Vector3d>& from,
                                const std::vector<Eigen::Vector3d>& to,
                                const RigidFitOptions& options) {
  CheckArgument(from.size() == to.size(), "FitRigid: the point sets differ in size");
  const std::vector<double>& weights = options.weights;
  CheckArgument(weights.empty() || weights.size() == from.size(),
                "FitRigid: one weight per point is needed");
  if (const std::string problem = options.Check(); !problem.empty())
    throw std::invalid_argument("FitRigid: " + problem);
  const size_t n = from.size();
  const auto weight = [&](size_t i) { return weights.empty() ? 1.0 : weights[i]; };

  double total = 0.0;
  int used = 0;
  Eigen::Vector3d mean_from = Eigen::Vector3d::Zero(), mean_to = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (!(weight(i) > 0.0)) continue;
    total += weight(i);
    ++used;
    mean_from += weight(i) * from[i];
    mean_to += weight(i) * to[i];
  }
  if (used < 3) return std::nullopt;
  mean_from /= total;
  mean_to /= total;

  // Cross-covariance H = sum w (to - mean_to)(from - mean_from)^T = U S V^T;
  // rotation = U diag(1, 1, det(U V^T)) V^T.
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (!(weight(i) > 0.0)) continue;
    const Eigen::Vector3d d_from = from[i] - mean_from;
    cross += weight(i) * (to[i] - mean_to) * d_from.transpose();
    scatter += weight(i) * d_from * d_from.transpose();
  }
  if (options.min_spread_m > 0.0) {
    // Eigenvalues ascending: the middle one is the spread in the second direction.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter, Eigen::EigenvaluesOnly);
    if (!(std::sqrt(std::max(0.0, eig.eigenvalues()[1]) / total) >= options.min_spread_m))
      return std::nullopt;
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (options.min_spread_ratio > 0.0) {
    const Eigen::Vector3d sigma = svd.singularValues();
    if (!(sigma(0) > 0.0) || sigma(1) < options.min_spread_ratio * sigma(0)) return std::nullopt;
  }
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0) d(2, 2) = -1.0;
  const Eigen::Matrix3d rotation = svd.matrixU() * d * svd.matrixV().transpose();
  return Rigid3d(Eigen::Quaterniond(rotation).normalized(), mean_to - rotation * mean_from);
}

}  // namespace hamilton
