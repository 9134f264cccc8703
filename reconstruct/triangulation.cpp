#include "reconstruct/triangulation.h"

#include <cmath>

#include <ceres/jet.h>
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

using Jet3 = ceres::Jet<double, 3>;

// Pixel of `point_in_world` in `camera` and its 2x3 Jacobian. False when the point is closer than
// min_depth in front of the camera.
bool ProjectWithJacobian(const Camera& camera, const Eigen::Vector3d& point_in_world,
                         double min_depth, Eigen::Vector2d* pixel, Eigen::Matrix<double, 2, 3>* J) {
  const Eigen::Vector3d p = camera.cam_from_world * point_in_world;
  if (!(p.z() > min_depth)) return false;
  const Eigen::Matrix3d r = camera.cam_from_world.RotationMatrix();
  Jet3 p_cam[3];
  for (int k = 0; k < 3; ++k) {
    p_cam[k].a = p[k];
    p_cam[k].v = r.row(k).transpose();  // d p_cam / d point_in_world
  }
  Jet3 intrinsics[kNumIntrinsics];
  for (int k = 0; k < kNumIntrinsics; ++k) intrinsics[k] = Jet3(camera.intrinsics[k]);
  Jet3 out[2];
  ProjectPointInCamera(intrinsics, p_cam, out);
  for (int k = 0; k < 2; ++k) {
    (*pixel)[k] = out[k].a;
    J->row(k) = out[k].v.transpose();
  }
  return true;
}

}  // namespace

bool RefineTriangulation(const Rig& rig, const std::vector<PointView>& views,
                         const TriangulationOptions& options, Eigen::Vector3d* point_in_world) {
  Eigen::Vector3d x = *point_in_world;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (const PointView& view : views) {
      Eigen::Vector2d pixel;
      Eigen::Matrix<double, 2, 3> j;
      if (!ProjectWithJacobian(rig.cameras[view.camera], x, options.min_depth_m, &pixel, &j))
        return false;
      const Eigen::Vector2d r = pixel - view.pixel;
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
