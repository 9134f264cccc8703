#include "solve/rigid_fit.h"

#include <Eigen/SVD>

#include "core/error.h"

namespace hamilton {

std::optional<Rigid3d> FitRigid(const std::vector<Eigen::Vector3d>& points_in_a,
                                const std::vector<Eigen::Vector3d>& points_in_b,
                                const std::vector<double>& weights, double min_spread_ratio) {
  CheckArgument(points_in_a.size() == points_in_b.size(), "FitRigid: point counts differ");
  CheckArgument(weights.empty() || weights.size() == points_in_a.size(),
                "FitRigid: one weight per point expected");
  const size_t n = points_in_a.size();
  auto weight = [&](size_t i) { return weights.empty() ? 1.0 : weights[i]; };

  double total = 0.0;
  int used = 0;
  Eigen::Vector3d mean_a = Eigen::Vector3d::Zero(), mean_b = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (!(weight(i) > 0.0)) continue;
    total += weight(i);
    ++used;
    mean_a += weight(i) * points_in_a[i];
    mean_b += weight(i) * points_in_b[i];
  }
  if (used < 3) return std::nullopt;
  mean_a /= total;
  mean_b /= total;

  // Cross-covariance H = sum w (b - mean_b)(a - mean_a)^T; R = U diag(1, 1, det(U V^T)) V^T.
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    if (!(weight(i) > 0.0)) continue;
    cross += weight(i) * (points_in_b[i] - mean_b) * (points_in_a[i] - mean_a).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();
  if (!(sigma(0) > 0.0) || sigma(1) < min_spread_ratio * sigma(0)) return std::nullopt;
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d rotation = svd.matrixU() * d * svd.matrixV().transpose();

  Rigid3d b_from_a;
  b_from_a.rotation = Eigen::Quaterniond(rotation).normalized();
  b_from_a.translation = mean_b - rotation * mean_a;
  return b_from_a;
}

}  // namespace hamilton
