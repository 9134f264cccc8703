#include "reconstruct/undistort_table.h"

#include <cmath>
#include <limits>

#include "core/error.h"

namespace hamilton {

std::string UndistortTableOptions::Check() const {
  if (!(cell_px > 0.0)) return "undistort_table.cell_px must be positive";
  if (!(margin_px >= 0.0)) return "undistort_table.margin_px must not be negative";
  if (max_newton_steps < 1) return "undistort_table.max_newton_steps must be at least 1";
  if (!(converged_residual > 0.0 && converged_residual < 1e-6))
    return "undistort_table.converged_residual must lie in (0, 1e-6)";
  return "";
}

UndistortTable::UndistortTable(const Camera& camera, const UndistortTableOptions& options)
    : camera_(camera), options_(options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  x0_ = -0.5 - options.margin_px;
  y0_ = -0.5 - options.margin_px;
  cols_ =
      static_cast<int>(std::ceil((camera.width + 2.0 * options.margin_px) / options.cell_px)) + 1;
  rows_ =
      static_cast<int>(std::ceil((camera.height + 2.0 * options.margin_px) / options.cell_px)) + 1;
  nodes_.resize(static_cast<size_t>(cols_) * rows_);
  for (int r = 0; r < rows_; ++r)
    for (int c = 0; c < cols_; ++c) {
      const Eigen::Vector2d pixel(x0_ + c * options.cell_px, y0_ + r * options.cell_px);
      // The nodes are only starts: the neighbour's value continued by Newton, or the camera's own
      // inversion where that fails (and for the first node).
      Eigen::Vector2d x = c > 0   ? nodes_[r * cols_ + c - 1]
                          : r > 0 ? nodes_[(r - 1) * cols_]
                                  : camera.UndistortToNormalized(pixel);
      const Eigen::Vector2d target((pixel.x() - camera.cx()) / camera.fx(),
                                   (pixel.y() - camera.cy()) / camera.fy());
      if (!Newton(target, 8, &x)) x = camera.UndistortToNormalized(pixel);
      nodes_[r * cols_ + c] = x;
    }
}

bool UndistortTable::Start(const Eigen::Vector2d& pixel, Eigen::Vector2d* x) const {
  const double u = (pixel.x() - x0_) / options_.cell_px;
  const double v = (pixel.y() - y0_) / options_.cell_px;
  // Written so that NaN fails too.
  if (!(u >= 0.0 && v >= 0.0 && u < cols_ - 1 && v < rows_ - 1)) return false;
  const int c = static_cast<int>(u), r = static_cast<int>(v);
  const double a = u - c, b = v - r;
  const Eigen::Vector2d* n = &nodes_[static_cast<size_t>(r) * cols_ + c];
  *x = (1.0 - b) * ((1.0 - a) * n[0] + a * n[1]) + b * ((1.0 - a) * n[cols_] + a * n[cols_ + 1]);
  return true;
}

bool UndistortTable::Newton(const Eigen::Vector2d& target, int max_steps,
                            Eigen::Vector2d* x) const {
  const double* k = camera_.intrinsics.data();
  for (int step = 0; step < max_steps; ++step) {
    Eigen::Matrix2d J;
    const Eigen::Vector2d r = DistortWithJacobian(k, *x, &J) - target;
    const double det = J(0, 0) * J(1, 1) - J(0, 1) * J(1, 0);
    if (!(std::abs(det) > 1e-12) || !r.allFinite()) return false;
    // x -= J^-1 r, the 2x2 inverse written out.
    x->x() -= (J(1, 1) * r.x() - J(0, 1) * r.y()) / det;
    x->y() -= (J(0, 0) * r.y() - J(1, 0) * r.x()) / det;
    if (r.cwiseAbs().maxCoeff() < options_.converged_residual) return x->allFinite();
  }
  return false;
}

Eigen::Vector2d UndistortTable::Exact(const Eigen::Vector2d& pixel) const {
  Eigen::Vector2d n = camera_.UndistortToNormalized(pixel);
  // The inversion may diverge far outside the lens' valid field: check by distorting back.
  Eigen::Vector2d back;
  DistortNormalized(camera_.intrinsics.data(), n.x(), n.y(), &back.x(), &back.y());
  const Eigen::Vector2d again(camera_.fx() * back.x() + camera_.cx(),
                              camera_.fy() * back.y() + camera_.cy());
  if (!n.allFinite() || !((again - pixel).norm() < 1e-3))
    n.setConstant(std::numeric_limits<double>::quiet_NaN());
  return n;
}

Eigen::Vector2d UndistortTable::Undistort(const Eigen::Vector2d& pixel) const {
  Eigen::Vector2d x;
  if (!Start(pixel, &x)) return Exact(pixel);
  const Eigen::Vector2d target((pixel.x() - camera_.cx()) / camera_.fx(),
                               (pixel.y() - camera_.cy()) / camera_.fy());
  if (!Newton(target, options_.max_newton_steps, &x)) return Exact(pixel);
  return x;
}

}  // namespace hamilton
