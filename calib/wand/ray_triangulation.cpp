#include "calib/wand/ray_triangulation.h"

#include <Eigen/Dense>

namespace hamilton {

std::optional<Eigen::Vector3d> NearestPointToRays(const std::vector<Ray>& rays) {
  if (rays.size() < 2) return std::nullopt;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Ray& ray : rays) {
    const Eigen::Matrix3d p =
        Eigen::Matrix3d::Identity() - ray.direction * ray.direction.transpose();
    a += p;
    b += p * ray.origin;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a);
  // Parallel rays leave one eigenvalue near zero.
  if (eigen.eigenvalues()(0) < 1e-9 * static_cast<double>(rays.size())) return std::nullopt;
  return a.ldlt().solve(b);
}

double DistanceToRay(const Ray& ray, const Eigen::Vector3d& point) {
  const Eigen::Vector3d d = point - ray.origin;
  return (d - ray.direction * ray.direction.dot(d)).norm();
}

}  // namespace hamilton
