#pragma once
// Triangulation of one 3D point from two or more calibrated views: a linear estimate in
// normalised image coordinates (the DLT system solved in closed form), refined by Gauss-Newton on
// the pixel reprojection error: by default with each view's distortion linearised at its
// measurement (the pinhole projection alone inside the loop, see
// TriangulationOptions::linearize_distortion), else through the full camera model.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rig.h"
#include "reconstruct/rig_geometry.h"

namespace hamilton {

// One view of a point: the camera (index into Rig::cameras), the measured distorted pixel and its
// undistorted normalised coordinates (Camera::UndistortToNormalized).
struct PointView {
  int camera = -1;
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();
  Eigen::Vector2d normalized = Eigen::Vector2d::Zero();
};

struct TriangulationOptions {
  int max_iterations = 10;         // Gauss-Newton steps
  double step_tolerance_m = 1e-9;  // stop when a step moves the point less than this
  // Also stop when the next step, extrapolated from the last two (Gauss-Newton converges at
  // least linearly: about step * step / previous step), would move the point less than
  // step_tolerance_m: the step that only confirms convergence is not computed. False: every
  // step is computed until one is below the tolerance (the results differ by less than it).
  bool stop_on_extrapolated_step = true;
  // Refine on each view's normalised residual n(X) - n_measured whitened by W = d pixel /
  // d normalised, the camera's distortion Jacobian (times the focal lengths) at the measured
  // undistorted point, computed once per view: W (n(X) - n_measured) is the pixel residual to
  // first order, and the loop projects through the pinhole alone. The minimum differs from the
  // pixel-space one by second order in the residual (the distortion's second derivative times the
  // squared residual, through the Gauss-Newton matrix: at most 0.11 um at a marker's 0.2 px noise
  // on the synthetic lenses; bounded and tested in triangulation_test.cpp, docs/triangulation.md).
  // False: Gauss-Newton through the full camera model.
  bool linearize_distortion = true;
  double min_depth_m = 0.05;  // the point must lie this far in front of every camera
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct TriangulatedPoint {
  Eigen::Vector3d point_in_world = Eigen::Vector3d::Zero();
  std::vector<double> residuals_px;  // reprojection error per view, pixels (in the views' order)
  // The point's projection into each view's camera, pixels (in the views' order): what a lookup
  // of the centroids near the point's image in those cameras needs, without projecting again.
  std::vector<Eigen::Vector2d> pixels;
  double rms_px = 0.0;  // RMS of residuals_px
  // RMS distance of the point to the views' rays, metres (what C3D stores as the residual).
  double rms_ray_distance_m = 0.0;
};

// Linear triangulation (DLT, SVD of the 2n x 4 system in normalised coordinates). nullopt when
// there are fewer than two views or the system is degenerate.
std::optional<Eigen::Vector3d> TriangulateDlt(const Rig& rig, const std::vector<PointView>& views);

// Gauss-Newton refinement of `point_in_world` on the pixel reprojection error (with the distortion
// linearised at the measurements when options.linearize_distortion). Returns false (and leaves
// the point as it was) when the point is behind a camera or the normal equations are singular.
bool RefineTriangulation(const Rig& rig, const std::vector<PointView>& views,
                         const TriangulationOptions& options, Eigen::Vector3d* point_in_world);

// Pixel residuals and ray distances of a point in its views. nullopt when it is behind a camera
// (closer than options.min_depth_m).
std::optional<TriangulatedPoint> EvaluatePoint(const Rig& rig, const std::vector<PointView>& views,
                                               const Eigen::Vector3d& point_in_world,
                                               const TriangulationOptions& options);

// Linear estimate, refinement and evaluation in one call; nullopt on failure.
std::optional<TriangulatedPoint> Triangulate(const Rig& rig, const std::vector<PointView>& views,
                                             const TriangulationOptions& options = {});
// The same with the rig's poses as matrices computed once (ComputeRigGeometry(rig)), into *out
// (its residual buffer reused: no allocation once it is large enough). The refinement starts from
// `start` when given (a point near the minimum, e.g. a prediction: no linear estimate), else from
// the linear estimate; either reaches the same minimum, to the step tolerance. False on failure
// (*out is then unspecified).
bool Triangulate(const Rig& rig, const RigGeometry& geometry, const std::vector<PointView>& views,
                 const TriangulationOptions& options, TriangulatedPoint* out,
                 const Eigen::Vector3d* start = nullptr);

}  // namespace hamilton
