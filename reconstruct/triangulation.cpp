#include "reconstruct/triangulation.h"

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

// Linear triangulation in closed form: the 2n x 4 DLT system A (X, 1) = 0 in normalised
// coordinates solved for X by least squares (3 x 3 normal equations), instead of the 4 x 4
// eigen-decomposition of TriangulateDlt. Both are starts for the Gauss-Newton refinement, which
// reaches the same minimum from either.
bool TriangulateLinear(const Poses& poses, const std::vector<PointView>& views,
                       Eigen::Vector3d* point) {
  if (views.size() < 2) return false;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const PointView& view : views) {
    const Eigen::Matrix3d& r = poses.rotations[view.camera];
    const Eigen::Vector3d& t = poses.translations[view.camera];
    const Eigen::Vector2d& n = view.normalized;
    if (!n.allFinite()) return false;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::RowVector3d row = n[axis] * r.row(2) - r.row(axis);
      const double rhs = t[axis] - n[axis] * t[2];
      ata.noalias() += row.transpose() * row;
      atb.noalias() += row.transpose() * rhs;
    }
  }
  const Eigen::LLT<Eigen::Matrix3d> llt(ata);
  if (llt.info() != Eigen::Success) return false;
  *point = llt.solve(atb);
  return point->allFinite();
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

bool Refine(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
            const TriangulationOptions& options, Eigen::Vector3d* point_in_world) {
  Eigen::Vector3d x = *point_in_world;
  double previous_step_m = 0.0;  // none yet: no extrapolation from the first step
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const PointView& view : views) {
      Eigen::Vector2d pixel;
      Eigen::Matrix<double, 2, 3> j;
      if (!ProjectWithJacobian(rig.cameras[view.camera], poses.rotations[view.camera],
                               poses.translations[view.camera], x, options.min_depth_m, &pixel, &j))
        return false;
      const Eigen::Vector2d r = pixel - view.pixel;
      jtj.noalias() += j.transpose() * j;
      jtr.noalias() += j.transpose() * r;
    }
    // The 3 x 3 normal equations by the closed-form inverse (cofactors): faster than a
    // factorisation at this size; a singular or indefinite J^T J fails.
    const double det = jtj.determinant();
    if (!(det > 0.0)) return false;
    const Eigen::Vector3d step = -(jtj.inverse() * jtr);
    if (!step.allFinite()) return false;
    x += step;
    const double step_m = step.norm();
    if (step_m < options.step_tolerance_m) break;
    if (options.stop_on_extrapolated_step &&
        step_m * step_m < options.step_tolerance_m * previous_step_m)
      break;  // the next step would be below the tolerance
    previous_step_m = step_m;
  }
  *point_in_world = x;
  return true;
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
    // Distance to the ray through the normalised coordinates, in the camera frame.
    const Eigen::Vector3d ray =
        Eigen::Vector3d(view.normalized.x(), view.normalized.y(), 1.0).normalized();
    sum_m += (p - p.dot(ray) * ray).squaredNorm();
  }
  const double n = static_cast<double>(views.size());
  result->rms_px = std::sqrt(sum_px / n);
  result->rms_ray_distance_m = std::sqrt(sum_m / n);
  return true;
}

bool TriangulateWithPoses(const Rig& rig, const Poses& poses, const std::vector<PointView>& views,
                          const TriangulationOptions& options, TriangulatedPoint* out) {
  Eigen::Vector3d point;
  return TriangulateLinear(poses, views, &point) && Refine(rig, poses, views, options, &point) &&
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
  if (!TriangulateWithPoses(rig, PoseStore(rig).poses(), views, options, &result))
    return std::nullopt;
  return result;
}

bool Triangulate(const Rig& rig, const RigGeometry& geometry, const std::vector<PointView>& views,
                 const TriangulationOptions& options, TriangulatedPoint* out) {
  return TriangulateWithPoses(rig, {geometry.rotations.data(), geometry.translations.data()}, views,
                              options, out);
}

}  // namespace hamilton
