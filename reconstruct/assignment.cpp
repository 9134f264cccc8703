#include "reconstruct/assignment.h"

#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "core/error.h"

namespace hamilton {

std::vector<int> SolveAssignment(const Eigen::MatrixXd& cost, double unassigned_cost) {
  const int rows = static_cast<int>(cost.rows()), cols = static_cast<int>(cost.cols());
  // Square problem of size rows + cols: dummy columns take unassigned rows, dummy rows take
  // unassigned columns, dummy meets dummy for free.
  const int n = rows + cols;
  auto c = [&](int i, int j) -> double {
    if (i < rows && j < cols) return std::min(cost(i, j), 2.0 * unassigned_cost + 1.0);
    if (i < rows || j < cols) return unassigned_cost;
    return 0.0;
  };
  // Potentials and augmenting paths (e-maxx formulation), 1-based with a virtual column 0.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(n + 1, 0.0);
  std::vector<int> p(n + 1, 0), way(n + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<int> row_to_col(rows, -1);
  for (int j = 1; j <= n; ++j) {
    const int i = p[j] - 1;
    if (i < rows && j - 1 < cols && cost(i, j - 1) <= 2.0 * unassigned_cost) row_to_col[i] = j - 1;
  }
  return row_to_col;
}

std::optional<Rigid3d> FitRigid(const std::vector<Eigen::Vector3d>& a,
                                const std::vector<Eigen::Vector3d>& b, double min_spread_m,
                                const std::vector<double>& weights) {
  CheckArgument(a.size() == b.size(), "FitRigid: the point sets differ in size");
  CheckArgument(weights.empty() || weights.size() == a.size(),
                "FitRigid: one weight per point is needed");
  const size_t n = a.size();
  if (n < 3) return std::nullopt;
  const auto w = [&](size_t i) { return weights.empty() ? 1.0 : weights[i]; };
  Eigen::Vector3d ca = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (size_t i = 0; i < n; ++i) {
    ca += w(i) * a[i];
    cb += w(i) * b[i];
    total += w(i);
  }
  if (!(total > 0.0)) return std::nullopt;
  ca /= total;
  cb /= total;
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i) {
    h += w(i) * (a[i] - ca) * (b[i] - cb).transpose();
    spread += w(i) * (a[i] - ca) * (a[i] - ca).transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(spread);
  // Eigenvalues ascending: the middle one is the spread in the second direction.
  if (!(std::sqrt(std::max(0.0, eig.eigenvalues()[1]) / total) >= min_spread_m))
    return std::nullopt;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  if ((svd.matrixV() * svd.matrixU().transpose()).determinant() < 0) d(2, 2) = -1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  Eigen::Quaterniond q(r);
  q.normalize();
  return Rigid3d(q, cb - r * ca);
}

}  // namespace hamilton
