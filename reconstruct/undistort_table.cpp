#include "reconstruct/undistort_table.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace hamilton {

namespace {

// Pixels a block of UndistortBatch holds on the stack.
constexpr int kBatch = 64;

// One Newton step on distort(u, v) = (tx, ty), written out for the batch loop:
// DistortWithJacobian's formulas (core/camera.cpp; kRational: with the rational model's quotient,
// else its denominator is exactly 1) and the 2x2 inverse of UndistortTable::Newton, without
// branches. *residual: the larger component of |distort - target| before the step; *det_abs: |det
// J| there.
template <bool kRational>
inline void BatchNewtonStep(const double* k, double tx, double ty, double* u, double* v,
                            double* residual, double* det_abs) {
  const double x = *u, y = *v;
  const double r2 = x * x + y * y;
  double radial = 1.0 + r2 * (k[kK1] + r2 * (k[kK2] + r2 * k[kK3]));
  double d_radial = k[kK1] + r2 * (2.0 * k[kK2] + 3.0 * r2 * k[kK3]);  // d radial / d r2
  if constexpr (kRational) {
    const double den = 1.0 + r2 * (k[kK4] + r2 * (k[kK5] + r2 * k[kK6]));
    const double d_den = k[kK4] + r2 * (2.0 * k[kK5] + 3.0 * r2 * k[kK6]);
    d_radial = (d_radial * den - radial * d_den) / (den * den);
    radial = radial / den;
  }
  const double p1 = k[kP1], p2 = k[kP2];
  const double ru = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x) - tx;
  const double rv = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y - ty;
  const double cross = 2.0 * x * y * d_radial + 2.0 * p1 * x + 2.0 * p2 * y;
  const double j00 = radial + 2.0 * x * x * d_radial + 2.0 * p1 * y + 6.0 * p2 * x;
  const double j11 = radial + 2.0 * y * y * d_radial + 6.0 * p1 * y + 2.0 * p2 * x;
  const double det = j00 * j11 - cross * cross;
  *u = x - (j11 * ru - cross * rv) / det;
  *v = y - (j00 * rv - cross * ru) / det;
  *residual = std::max(std::abs(ru), std::abs(rv));
  *det_abs = std::abs(det);
}

// Two Newton steps for each of n pixels (targets tx, ty; starts and results u, v). residual[i]:
// the residual before the second step (UndistortTable::Newton stops after a step that starts
// below converged_residual); det_abs[i]: the smaller |det J| of the two steps (Newton gives up
// at or below 1e-12).
// The arrays do not overlap (__restrict): the compiler vectorises the loop without run-time
// overlap tests (six arrays need more than it makes).
template <bool kRational>
void TwoNewtonSteps(const double* intrinsics, int n, const double* __restrict tx,
                    const double* __restrict ty, double* __restrict u, double* __restrict v,
                    double* __restrict residual, double* __restrict det_abs) {
  // A local copy of the coefficients: no store in the loop can change them.
  double k[kNumIntrinsics];
  std::copy(intrinsics, intrinsics + kNumIntrinsics, k);
  for (int i = 0; i < n; ++i) {
    double x = u[i], y = v[i], residual0, residual1, det0, det1;
    BatchNewtonStep<kRational>(k, tx[i], ty[i], &x, &y, &residual0, &det0);
    BatchNewtonStep<kRational>(k, tx[i], ty[i], &x, &y, &residual1, &det1);
    u[i] = x;
    v[i] = y;
    residual[i] = residual1;
    det_abs[i] = std::min(det0, det1);
  }
}

// TwoNewtonSteps for a lens with (rational) or without the rational model's quotient.
inline void TwoNewtonSteps(bool rational, const double* k, int n, const double* tx,
                           const double* ty, double* u, double* v, double* residual,
                           double* det_abs) {
  if (rational)
    TwoNewtonSteps<true>(k, n, tx, ty, u, v, residual, det_abs);
  else
    TwoNewtonSteps<false>(k, n, tx, ty, u, v, residual, det_abs);
}

}  // namespace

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
  rational_ = camera.intrinsics[kK4] != 0.0 || camera.intrinsics[kK5] != 0.0 ||
              camera.intrinsics[kK6] != 0.0;
  x0_ = -0.5 - options.margin_px;
  y0_ = -0.5 - options.margin_px;
  cols_ =
      static_cast<int>(std::ceil((camera.width + 2.0 * options.margin_px) / options.cell_px)) + 1;
  rows_ =
      static_cast<int>(std::ceil((camera.height + 2.0 * options.margin_px) / options.cell_px)) + 1;
  nodes_.resize(static_cast<size_t>(cols_) * rows_);
  for (int r = 0; r < rows_; ++r) BuildRow(r);
}

void UndistortTable::BuildRow(int r) {
  // The nodes are only starts. From the third row on, each starts where the two nodes above it
  // point (extrapolated: about 1e-4 off), and four Newton steps of the batch loop converge; the
  // first two rows, and the nodes where that does not converge, are the left neighbour's value
  // continued by Newton (the one above for the first column), or the camera's own inversion where
  // that fails too (and for the first node).
  std::vector<double> tx(cols_), ty(cols_), u(cols_), v(cols_), residual(cols_), det_abs(cols_);
  Eigen::Vector2d* row = &nodes_[static_cast<size_t>(r) * cols_];
  for (int c = 0; c < cols_; ++c) {
    tx[c] = (x0_ + c * options_.cell_px - camera_.cx()) / camera_.fx();
    ty[c] = (y0_ + r * options_.cell_px - camera_.cy()) / camera_.fy();
    if (r < 2) continue;
    const Eigen::Vector2d start = 2.0 * row[c - cols_] - row[c - 2 * cols_];
    u[c] = start.x();
    v[c] = start.y();
  }
  if (r >= 2) {
    for (int pass = 0; pass < 2; ++pass)
      TwoNewtonSteps(rational_, camera_.intrinsics.data(), cols_, tx.data(), ty.data(), u.data(),
                     v.data(), residual.data(), det_abs.data());
  }
  for (int c = 0; c < cols_; ++c) {
    row[c] = Eigen::Vector2d(u[c], v[c]);
    if (r >= 2 && det_abs[c] > 1e-12 && row[c].allFinite() &&
        residual[c] < options_.converged_residual)
      continue;
    const Eigen::Vector2d pixel(x0_ + c * options_.cell_px, y0_ + r * options_.cell_px);
    row[c] = c > 0 ? row[c - 1] : r > 0 ? row[-cols_] : camera_.UndistortToNormalized(pixel);
    if (!Newton(Eigen::Vector2d(tx[c], ty[c]), 8, &row[c]))
      row[c] = camera_.UndistortToNormalized(pixel);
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

void UndistortTable::UndistortBatch(const Centroid* centroids, int n, Eigen::Vector2d* out) const {
  if (options_.max_newton_steps < 2) {  // fewer steps than a block takes: one by one
    for (int i = 0; i < n; ++i) out[i] = Undistort(centroids[i].pixel);
    return;
  }
  for (int first = 0; first < n; first += kBatch)
    UndistortBlock(centroids + first, std::min(kBatch, n - first), out + first);
}

void UndistortTable::UndistortBlock(const Centroid* centroids, int n, Eigen::Vector2d* out) const {
  double tx[kBatch], ty[kBatch], u[kBatch], v[kBatch], residual[kBatch], det_abs[kBatch];
  bool on_table[kBatch];
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d& pixel = centroids[i].pixel;
    tx[i] = (pixel.x() - camera_.cx()) / camera_.fx();
    ty[i] = (pixel.y() - camera_.cy()) / camera_.fy();
    Eigen::Vector2d start(tx[i], ty[i]);  // harmless where the pixel is off the table
    on_table[i] = Start(pixel, &start);
    u[i] = start.x();
    v[i] = start.y();
  }
  TwoNewtonSteps(rational_, camera_.intrinsics.data(), n, tx, ty, u, v, residual, det_abs);
  for (int i = 0; i < n; ++i) {
    out[i] = Eigen::Vector2d(u[i], v[i]);
    const bool healthy = on_table[i] && det_abs[i] > 1e-12 && out[i].allFinite();
    if (healthy && residual[i] < options_.converged_residual) continue;
    // As Undistort: the remaining steps from where the two left off, else the camera's inversion.
    if (!healthy || !Newton(Eigen::Vector2d(tx[i], ty[i]), options_.max_newton_steps - 2, &out[i]))
      out[i] = Exact(centroids[i].pixel);
  }
}

}  // namespace hamilton
