#pragma once
// What the correspondence needs of the rig that does not change from frame to frame, computed
// once per take: camera centres and poses as matrices (for ray intersections and projections
// without a quaternion per call) and the essential matrix of every camera pair (the epipolar
// prefilter).

#include <vector>

#include <Eigen/Core>

#include "core/rig.h"

namespace hamilton {

struct RigGeometry {
  std::vector<Eigen::Vector3d> centers_in_world;  // metres
  std::vector<Eigen::Matrix3d> rotations;         // cam_from_world rotation
  std::vector<Eigen::Vector3d> translations;      // cam_from_world translation, metres
  // essential[a * n + b] for a < b, between normalised coordinates: x_b^T E_ab x_a = 0.
  std::vector<Eigen::Matrix3d> essential;
  int num_cameras() const { return static_cast<int>(centers_in_world.size()); }
  const Eigen::Matrix3d& Essential(int a, int b) const {
    return essential[static_cast<size_t>(a) * centers_in_world.size() + b];
  }
};

RigGeometry ComputeRigGeometry(const Rig& rig);

}  // namespace hamilton
