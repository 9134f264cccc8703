#include "reconstruct/triangulation.h"

#include <array>
#include <cmath>

#include <Eigen/Dense>

namespace hamilton {

std::string TriangulationOptions::Check() const {
  if (max_iterations < 0) return "triangulation.max_iterations must not be negative";
  if (!(step_tolerance_m >= 0.0)) return "triangulation.step_tolerance_m must not be negative";
  if (!(min_depth_m > 0.0)) return "triangulation.min_depth_m must be positive";
  return "";
}

std::optional<Eigen::Vector3d> TriangulateDlt(const Rig& rig, const std::vector<PointView>& views) {
  if (views.size() < 2) return std::nullopt;
  // The 2n x 4 system A X = 0 solved through its 4 x 4 normal matrix A^T A: the eigenvector of the
  // smallest eigenvalue (the last right singular vector of A).
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  for (const PointView& view : views) {
    const Rigid3d& cam_from_world = rig.cameras[view.camera].cam_from_world;
    Eigen::Matrix<double, 3, 4> p;
    p.leftCols<3>() = cam_from_world.RotationMatrix();
    p.col(3) = cam_from_world.translation;
    const Eigen::Vector2d& n = view.normalized;
    if (!n.allFinite()) return std::nullopt;
    const Eigen::RowVector4d r0 = n.x() * p.row(2) - p.row(0);
    const Eigen::RowVector4d r1 = n.y() * p.row(2) - p.row(1);
    ata.noalias() += r0.transpose() * r0 + r1.transpose() * r1;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(ata);
  const Eigen::Vector4d x = eig.eigenvectors().col(0);
  if (!(std::abs(x[3]) > 1e-12)) return std::nullopt;
  const Eigen::Vector3d point = x.head<3>() / x[3];
  if (!point.allFinite()) return std::nullopt;
  return point;
}

namespace {

// The cam_from_world poses of the rig's cameras as matrices, indexed by rig camera.
struct Poses {
  const Eigen::Matrix3d* rotations;
  const Eigen::Vector3d* translations;
};

// A symmetric 3 x 3 system A x = b accumulated term by term (the upper triangle of A only) and
// solved by the closed-form inverse (cofactors): faster than a factorisation at this size.
struct Symmetric3 {
  double a00 = 0.0, a01 = 0.0, a02 = 0.0, a11 = 0.0, a12 = 0.0, a22 = 0.0;
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  // A += the upper triangle of u v^T (a sum of such terms must be symmetric: u u^T, or
  // b0 c0^T + b1 c1^T with c = M b, M symmetric).
  void AddProduct(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    a00 += u.x() * v.x();
    a01 += u.x() * v.y();
    a02 += u.x() * v.z();
    a11 += u.y() * v.y();
    a12 += u.y() * v.z();
    a22 += u.z() * v.z();
  }
  // x = A^-1 b; false when det(A) <= 0 (A is a sum of positive semi-definite terms in every
  // caller, so that means singular) or x is not finite.
  bool Solve(Eigen::Vector3d* x) const {
    const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22,
                 c02 = a01 * a12 - a02 * a11, c11 = a00 * a22 - a02 * a02,
                 c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    const double det = a00 * c00 + a01 * c01 + a02 * c02;
    if (!(det > 0.0)) return false;
    const double inv_det = 1.0 / det;
    *x = inv_det * Eigen::Vector3d(c00 * b.x() + c01 * b.y() + c02 * b.z(),
                                   c01 * b.x() + c11 * b.y() + c12 * b.z(),
                                   c02 * b.x() + c12 * b.y() + c22 * b.z());
    return x->allFinite();
  }
};

// Linear triangulation in closed form: the 2n x 4 DLT system A (X, 1) = 0 in normalised
// coordinates solved for X by least squares (3 x 3 normal equations), instead of the 4 x 4
// eigen-decomposition of TriangulateDlt. Both are starts for the Gauss-Newton refinement, which
// reaches the same minimum from either.
bool TriangulateLinear(const Poses& poses, const std::vector<PointView>& views,
                       Eigen::Vector3d* point) {
  if (views.size() < 2) return false;
  Symmetric3 normal;
  for (const PointView& view : views) {
    const Eigen::Matrix3d& r = poses.rotations[view.camera];
    const Eigen::Vector3d& t = poses.translations[view.camera];
    const Eigen::Vector2d& n = view.normalized;
    if (!n.allFinite()) return false;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector3d row = n[axis] * r.row(2).transpose() - r.row(axis).transpose();
      normal.AddProduct(row, row);
      normal.b += (t[axis] - n[axis] * t[2]) * row;
    }
  }
  return normal.Solve(point);
}

// Pixel of `point_in_world` in `camera` and its analytic 2x3 Jacobian: d pixel / d normalised
// (focal lengths times the distortion's Jacobian) times d normalised / d camera point times the
// rotation. False when the point is closer than min_depth in front of the camera.
bool ProjectWithJacobian(const Camera& camera, const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& translation, const Eigen::Vector3d& point_in_world,
                         double min_depth, Eigen::Vector2d* pixel, Eigen::Matrix<double, 2, 3>* J) {
  const Eigen::Vector3d p = rotation * point_in_world + translation;
  if (!(p.z() > min_depth)) return false;
  const double inv_z = 1.0 / p.z();
  const Eigen::Vector2d normalized(p.x() * inv_z, p.y() * inv_z);
  Eigen::Matrix2d d_distorted;
  const Eigen::Vector2d distorted =
      DistortWithJacobian(camera.intrinsics.data(), normalized, &d_distorted);
  *pixel = Eigen::Vector2d(camera.fx() * distorted.x() + camera.cx(),
                           camera.fy() * distorted.y() + camera.cy());
  Eigen::Matrix<double, 2, 3> d_normalized;
  d_normalized << inv_z, 0.0, -normalized.x() * inv_z, 0.0, inv_z, -normalized.y() * inv_z;
  Eigen::Matrix2d d_pixel = d_distorted;
  d_pixel.row(0) *= camera.fx();
  d_pixel.row(1) *= camera.fy();
  J->noalias() = d_pixel * d_normalized * rotation;
  return true;
}

// Applies a Gauss-Newton step to *x; true when the refinement has converged: the step, or the next
// one extrapolated from the last two, is below the tolerance (TriangulationOptions).
bool StepConverged(const Eigen::Vector3d& step, const TriangulationOptions& options,
                   double* previous_step_m, Eigen::Vector3d* x) {
  *x += step;
  const double step_m = step.norm();
  if (step_m < options.step_tolerance_m) return true;
  if (options.stop_on_extrapolated_step &&
      step_m * step_m < options.step_tolerance_m * *previous_step_m)
    return true;  // the next step would be below the tolerance
  *previous_step_m = step_m;
  return false;
}

// One Gauss-Newton step at x through the full camera model (the pixel residuals and their
// analytic Jacobians) into *step.
bool PixelStep(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
               const TriangulationOptions& options, const Eigen::Vector3d& x,
               Eigen::Vector3d* step) {
  Symmetric3 normal;  // J^T J step = -J^T r
  for (const PointView& view : views) {
    Eigen::Vector2d pixel;
    Eigen::Matrix<double, 2, 3> j;
    if (!ProjectWithJacobian(rig.cameras[view.camera], poses.rotations[view.camera],
                             poses.translations[view.camera], x, options.min_depth_m, &pixel, &j))
      return false;
    const Eigen::Vector2d r = pixel - view.pixel;
    for (int row = 0; row < 2; ++row)
      normal.AddProduct(j.row(row).transpose(), j.row(row).transpose());
    normal.b.noalias() -= j.transpose() * r;
  }
  return normal.Solve(step);
}

// Gauss-Newton through the full camera model.
bool RefineInPixels(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
                    const TriangulationOptions& options, Eigen::Vector3d* point_in_world) {
  Eigen::Vector3d x = *point_in_world;
  double previous_step_m = 0.0;  // none yet: no extrapolation from the first step
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    Eigen::Vector3d step;
    if (!PixelStep(rig, poses, views, options, x, &step)) return false;
    if (StepConverged(step, options, &previous_step_m, &x)) break;
  }
  *point_in_world = x;
  return true;
}

// A view of the linearised refinement: the pose, the measured undistorted normalised point m and
// the information of its normalised residual, M = W^T W with W = diag(fx, fy) D'(m) (the pixel
// residual's Jacobian in normalised coordinates), symmetric: m00, m01, m11.
struct WhitenedView {
  const Eigen::Matrix3d* rotation;
  const Eigen::Vector3d* translation;
  double mx, my;
  double m00, m01, m11;
};

WhitenedView Whiten(const Rig& rig, const Poses& poses, const PointView& view) {
  const Camera& camera = rig.cameras[view.camera];
  Eigen::Matrix2d d_distorted;
  DistortWithJacobian(camera.intrinsics.data(), view.normalized, &d_distorted);
  Eigen::Matrix2d w = d_distorted;
  w.row(0) *= camera.fx();
  w.row(1) *= camera.fy();
  const Eigen::Matrix2d m = w.transpose() * w;
  return {&poses.rotations[view.camera],
          &poses.translations[view.camera],
          view.normalized.x(),
          view.normalized.y(),
          m(0, 0),
          m(0, 1),
          m(1, 1)};
}

// Adds one view's whitened normalised residual to the normal equations of the step at x. With
// p = R x + t and n = (p_x, p_y) / p_z: the rows of J = d n / d x are (r0 - n_x r2) / p_z and
// (r1 - n_y r2) / p_z (r_i the rows of R). False when the point lies closer than min_depth in
// front of the camera.
bool AddWhitenedView(const WhitenedView& v, const Eigen::Vector3d& x, double min_depth,
                     Symmetric3* normal) {
  const Eigen::Matrix3d& r = *v.rotation;
  const Eigen::Vector3d p = r * x + *v.translation;
  if (!(p.z() > min_depth)) return false;
  const double inv_z = 1.0 / p.z();
  const double nx = p.x() * inv_z, ny = p.y() * inv_z;
  const double dx = nx - v.mx, dy = ny - v.my;
  // The rows of J = d n / d x and of M J.
  const Eigen::Vector3d j0 = inv_z * (r.row(0).transpose() - nx * r.row(2).transpose());
  const Eigen::Vector3d j1 = inv_z * (r.row(1).transpose() - ny * r.row(2).transpose());
  const Eigen::Vector3d c0 = v.m00 * j0 + v.m01 * j1;
  const Eigen::Vector3d c1 = v.m01 * j0 + v.m11 * j1;
  normal->AddProduct(j0, c0);  // J^T M J = j0 c0^T + j1 c1^T
  normal->AddProduct(j1, c1);
  normal->b -= dx * c0 + dy * c1;  // -J^T M (n - m): the step solves J^T M J step = this
  return true;
}

// Gauss-Newton on the whitened normalised residuals (TriangulationOptions::linearize_distortion):
// the distortion's Jacobian once per view, the pinhole projection alone in the loop.
bool RefineLinearized(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
                      const TriangulationOptions& options, Eigen::Vector3d* point_in_world) {
  // Rigs of up to kOnStack cameras need no allocation.
  constexpr size_t kOnStack = 32;
  std::array<WhitenedView, kOnStack> on_stack;
  std::vector<WhitenedView> on_heap;
  WhitenedView* whitened = on_stack.data();
  if (views.size() > kOnStack) {
    on_heap.resize(views.size());
    whitened = on_heap.data();
  }
  for (size_t i = 0; i < views.size(); ++i) whitened[i] = Whiten(rig, poses, views[i]);
  Eigen::Vector3d x = *point_in_world;
  double previous_step_m = 0.0;  // none yet: no extrapolation from the first step
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    Symmetric3 normal;
    for (size_t i = 0; i < views.size(); ++i)
      if (!AddWhitenedView(whitened[i], x, options.min_depth_m, &normal)) return false;
    Eigen::Vector3d step;
    if (!normal.Solve(&step)) return false;
    if (StepConverged(step, options, &previous_step_m, &x)) break;
  }
  *point_in_world = x;
  return true;
}

bool Refine(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
            const TriangulationOptions& options, Eigen::Vector3d* point_in_world) {
  return options.linearize_distortion ? RefineLinearized(rig, poses, views, options, point_in_world)
                                      : RefineInPixels(rig, poses, views, options, point_in_world);
}

// Pixel residuals and ray distances of the point into *result (its buffer reused).
bool Evaluate(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
              const Eigen::Vector3d& point_in_world, const TriangulationOptions& options,
              TriangulatedPoint* result) {
  result->point_in_world = point_in_world;
  result->residuals_px.clear();
  result->pixels.clear();
  double sum_px = 0.0, sum_m = 0.0;
  for (const PointView& view : views) {
    const Camera& camera = rig.cameras[view.camera];
    const Eigen::Vector3d p =
        poses.rotations[view.camera] * point_in_world + poses.translations[view.camera];
    if (!(p.z() > options.min_depth_m)) return false;
    Eigen::Vector2d pixel;
    ProjectPointInCamera(camera.intrinsics.data(), p.data(), pixel.data());
    const double e = (pixel - view.pixel).norm();
    result->residuals_px.push_back(e);
    result->pixels.push_back(pixel);
    sum_px += e * e;
    // Distance to the ray through the normalised coordinates u = (m, 1), in the camera frame:
    // |p x u| / |u| (no square root of |u| needed for the squared distance).
    const Eigen::Vector3d u(view.normalized.x(), view.normalized.y(), 1.0);
    sum_m += p.cross(u).squaredNorm() / u.squaredNorm();
  }
  const double n = static_cast<double>(views.size());
  result->rms_px = std::sqrt(sum_px / n);
  result->rms_ray_distance_m = std::sqrt(sum_m / n);
  return true;
}

bool TriangulateWithPoses(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
                          const TriangulationOptions& options, const Eigen::Vector3d* start,
                          TriangulatedPoint* out) {
  Eigen::Vector3d point;
  if (start && views.size() >= 2 && start->allFinite()) {
    // The linear start checks that every view's normalised point is finite; a given start skips
    // it, so the check is made here (a centroid off the lens's valid field undistorts to NaN).
    for (const PointView& view : views)
      if (!view.normalized.allFinite()) return false;
    point = *start;
  } else if (!TriangulateLinear(poses, views, &point)) {
    return false;
  }
  return Refine(rig, poses, views, options, &point) &&
         Evaluate(rig, poses, views, point, options, out);
}

// The rig's poses as matrices, for the calls without a RigGeometry.
struct PoseStore {
  explicit PoseStore(const Rig& rig) {
    for (const Camera& camera : rig.cameras) {
      rotations.push_back(camera.cam_from_world.RotationMatrix());
      translations.push_back(camera.cam_from_world.translation);
    }
  }
  Poses poses() const { return {rotations.data(), translations.data()}; }
  std::vector<Eigen::Matrix3d> rotations;
  std::vector<Eigen::Vector3d> translations;
};

}  // namespace

bool RefineTriangulation(const Rig& rig, const std::vector<PointView>& views,
                         const TriangulationOptions& options, Eigen::Vector3d* point_in_world) {
  return Refine(rig, PoseStore(rig).poses(), views, options, point_in_world);
}

std::optional<TriangulatedPoint> EvaluatePoint(const Rig& rig, const std::vector<PointView>& views,
                                               const Eigen::Vector3d& point_in_world,
                                               const TriangulationOptions& options) {
  TriangulatedPoint result;
  if (!Evaluate(rig, PoseStore(rig).poses(), views, point_in_world, options, &result))
    return std::nullopt;
  return result;
}

std::optional<TriangulatedPoint> Triangulate(const Rig& rig, const std::vector<PointView>& views,
                                             const TriangulationOptions& options) {
  TriangulatedPoint result;
  if (!TriangulateWithPoses(rig, PoseStore(rig).poses(), views, options, nullptr, &result))
    return std::nullopt;
  return result;
}

bool Triangulate(const Rig& rig, const RigGeometry& geometry, const std::vector<PointView>& views,
                 const TriangulationOptions& options, TriangulatedPoint* out,
                 const Eigen::Vector3d* start) {
  return TriangulateWithPoses(rig, {geometry.rotations.data(), geometry.translations.data()}, views,
                              options, start, out);
}

}  // namespace hamilton
