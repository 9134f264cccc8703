#include "reconstruct/assignment.h"

#include <algorithm>
#include <limits>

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

}  // namespace hamilton
