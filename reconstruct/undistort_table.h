#pragma once
// Fast undistortion of one camera's pixels, exact to rounding: a table of the inverse distortion
// on a coarse grid over the image (computed once per camera and take) gives a start a few 1e-5 of
// normalised coordinates off, from which one or two Newton steps with the analytic Jacobian reach
// the root that Camera::UndistortToNormalized converges to (to ~1e-12 px). Pixels off the table
// and pixels whose Newton steps do not converge within a few steps go through
// Camera::UndistortToNormalized itself, so the results never depend on the table beyond rounding.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/camera.h"
#include "core/centroids.h"

namespace hamilton {

struct UndistortTableOptions {
  double cell_px = 32.0;     // grid spacing, pixels
  double margin_px = 64.0;   // the grid extends this far outside the image
  int max_newton_steps = 4;  // from the table's start; beyond, the camera's own inversion
  // Newton stops one step after the residual falls below this (normalised units): that last step
  // squares it (quadratic convergence), to rounding.
  double converged_residual = 1e-9;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

class UndistortTable {
 public:
  UndistortTable(const Camera& camera, const UndistortTableOptions& options = {});
  // Normalised undistorted coordinates (x/z, y/z) of a distorted pixel, as
  // camera.UndistortToNormalized(pixel) returns them (to ~1e-12 px), or NaN where that inversion
  // does not come back to the pixel when distorted again (within 1e-3 px: far outside the lens'
  // valid field, where the model folds over).
  Eigen::Vector2d Undistort(const Eigen::Vector2d& pixel) const;
  // Undistort(centroids[k].pixel) into out[k] for k < n, the same iteration for a batch: every
  // pixel on the table takes two Newton steps in a loop without branches (which the compiler
  // vectorises), then those whose residual before the second step was not yet below
  // converged_residual (or that are off the table, or not finite) go on alone as Undistort does.
  // Agrees with Undistort to rounding (~1e-15 of normalised coordinates: a converged pixel may
  // take one step more than Undistort gives it, a step of the order of rounding).
  void UndistortBatch(const Centroid* centroids, int n, Eigen::Vector2d* out) const;

 private:
  // Row r of the nodes, the rows above it done.
  void BuildRow(int r);
  // A block of UndistortBatch: at most kBatch (64, undistort_table.cpp) pixels.
  void UndistortBlock(const Centroid* centroids, int n, Eigen::Vector2d* out) const;
  // Bilinear start from the grid; false off the grid (or for a non-finite pixel).
  bool Start(const Eigen::Vector2d& pixel, Eigen::Vector2d* x) const;
  // Newton from *x on distort(x) = target, at most max_steps; false when it does not converge.
  bool Newton(const Eigen::Vector2d& target, int max_steps, Eigen::Vector2d* x) const;
  // The camera's own inversion, checked by distorting back (NaN when that fails).
  Eigen::Vector2d Exact(const Eigen::Vector2d& pixel) const;

  Camera camera_;
  UndistortTableOptions options_;
  bool rational_ = false;       // k4, k5 or k6 non-zero: the radial factor is a quotient
  double x0_ = 0.0, y0_ = 0.0;  // pixel of node (0, 0)
  int cols_ = 0, rows_ = 0;
  std::vector<Eigen::Vector2d> nodes_;  // row-major, normalised coordinates
};

}  // namespace hamilton
