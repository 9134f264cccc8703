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

// A view's camera pose as a matrix, converted once per refinement rather than once per step.
struct ViewPose {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
};

// Pixel of `point_in_world` in `camera` and its analytic 2x3 Jacobian: d pixel / d normalised
// (focal lengths times the distortion's Jacobian) times d normalised / d camera point times the
// rotation. False when the point is closer than min_depth in front of the camera.
bool ProjectWithJacobian(const Camera& camera, const ViewPose& pose,
                         const Eigen::Vector3d& point_in_world, double min_depth,
                         Eigen::Vector2d* pixel, Eigen::Matrix<double, 2, 3>* J) {
  const Eigen::Vector3d p = pose.rotation * point_in_world + pose.translation;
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
  J->noalias() = d_pixel * d_normalized * pose.rotation;
  return true;
}

}  // namespace

bool RefineTriangulation(const Rig& rig, const std::vector<PointView>& views,
                         const TriangulationOptions& options, Eigen::Vector3d* point_in_world) {
  std::vector<ViewPose> poses;
  poses.reserve(views.size());
  for (const PointView& view : views) {
    const Rigid3d& cam_from_world = rig.cameras[view.camera].cam_from_world;
    poses.push_back({cam_from_world.RotationMatrix(), cam_from_world.translation});
  }
  Eigen::Vector3d x = *point_in_world;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (size_t v = 0; v < views.size(); ++v) {
      Eigen::Vector2d pixel;
      Eigen::Matrix<double, 2, 3> j;
      if (!ProjectWithJacobian(rig.cameras[views[v].camera], poses[v], x, options.min_depth_m,
                               &pixel, &j))
        return false;
      const Eigen::Vector2d r = pixel - views[v].pixel;
      jtj += j.transpose() * j;
      jtr += j.transpose() * r;
    }
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(jtj);
    if (ldlt.info() != Eigen::Success) return false;
    const Eigen::Vector3d step = -ldlt.solve(jtr);
    if (!step.allFinite()) return false;
    x += step;
    if (step.norm() < options.step_tolerance_m) break;
  }
  *point_in_world = x;
  return true;
}

std::optional<TriangulatedPoint> EvaluatePoint(const Rig& rig, const std::vector<PointView>& views,
                                               const Eigen::Vector3d& point_in_world,
                                               const TriangulationOptions& options) {
  TriangulatedPoint result;
  result.point_in_world = point_in_world;
  result.residuals_px.reserve(views.size());
  double sum_px = 0.0, sum_m = 0.0;
  for (const PointView& view : views) {
    const Camera& camera = rig.cameras[view.camera];
    const std::optional<Eigen::Vector2d> pixel =
        camera.Project(point_in_world, options.min_depth_m);
    if (!pixel) return std::nullopt;
    const double e = (*pixel - view.pixel).norm();
    result.residuals_px.push_back(e);
    sum_px += e * e;
    // Distance to the ray through the normalised coordinates, in the camera frame.
    const Eigen::Vector3d p = camera.cam_from_world * point_in_world;
    const Eigen::Vector3d ray =
        Eigen::Vector3d(view.normalized.x(), view.normalized.y(), 1.0).normalized();
    sum_m += (p - p.dot(ray) * ray).squaredNorm();
  }
  const double n = static_cast<double>(views.size());
  result.rms_px = std::sqrt(sum_px / n);
  result.rms_ray_distance_m = std::sqrt(sum_m / n);
  return result;
}

std::optional<TriangulatedPoint> Triangulate(const Rig& rig, const std::vector<PointView>& views,
                                             const TriangulationOptions& options) {
  std::optional<Eigen::Vector3d> point = TriangulateDlt(rig, views);
  if (!point) return std::nullopt;
  if (!RefineTriangulation(rig, views, options, &*point)) return std::nullopt;
  return EvaluatePoint(rig, views, *point, options);
}

}  // namespace hamilton
