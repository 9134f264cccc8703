#pragma once
// The point nearest (least squares) to two or more rays: each ray is a centre and a unit direction,
// world frame, metres. Used for first guesses of the wand calibration, which then refines
// everything by bundle adjustment.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace hamilton {

struct Ray {
  Eigen::Vector3d origin;
  Eigen::Vector3d direction;  // unit
};

// argmin_x sum_i |(I - d_i d_i^T)(x - o_i)|^2; nullopt for fewer than two rays or (nearly)
// parallel ones.
std::optional<Eigen::Vector3d> NearestPointToRays(const std::vector<Ray>& rays);

// The distance from `point` to `ray`, metres.
double DistanceToRay(const Ray& ray, const Eigen::Vector3d& point);

}  // namespace hamilton
