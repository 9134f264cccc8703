#pragma once
// A random pose of the synthetic humanoid as one frame of shuffled, noisy, unlabelled points with
// ghosts, for the tests of the any-pose labelling (segment matching, kinematic chain).

#include <algorithm>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "core/skeleton.h"
#include "synthetic/humanoid.h"
#include "synthetic/motion.h"

namespace hamilton::testing {

constexpr double kNoiseM = 0.0005;  // per coordinate, as the reconstruction's sub-millimetre noise

// A mid-stride walk pose of the humanoid with every joint turned further at random (up to 0.3 rad
// about a random axis), the whole body moved anywhere and turned any way: every marker as a noisy
// point, shuffled, plus `ghosts` random points in the body's box. truth[k]: the marker of point k
// (-1 for a ghost).
struct Scene {
  Skeleton skeleton;
  std::vector<Rigid3d> world_from_segment;
  std::vector<Eigen::Vector3d> points;
  std::vector<int> truth;
};

inline Scene RandomPose(uint32_t seed, int ghosts) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, kNoiseM);
  Scene scene;
  const Humanoid humanoid = MakeHumanoid();
  scene.skeleton = humanoid.skeleton;
  SkeletonPose pose = GenerateWalk(humanoid, {}, 120.0, 160).back();
  for (Eigen::Quaterniond& q : pose.rotations) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    q = (q * Eigen::AngleAxisd(0.3 * u(rng), axis)).normalized();
  }
  pose.rotations[0] =
      Eigen::AngleAxisd(M_PI * u(rng), Eigen::Vector3d::UnitZ()) * pose.rotations[0];
  pose.root_translation += Eigen::Vector3d(2.0 * u(rng), 2.0 * u(rng), 0.0);
  scene.world_from_segment = ForwardKinematics(scene.skeleton, pose);
  const std::vector<Eigen::Vector3d> markers = MarkerPositions(scene.skeleton, pose);
  std::vector<std::pair<Eigen::Vector3d, int>> all;
  for (size_t m = 0; m < markers.size(); ++m)
    all.emplace_back(markers[m] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
                     static_cast<int>(m));
  const Eigen::Vector3d root = pose.root_translation;
  for (int g = 0; g < ghosts; ++g)
    all.emplace_back(root + Eigen::Vector3d(0.5 * u(rng), 0.5 * u(rng), 0.9 * u(rng)), -1);
  std::shuffle(all.begin(), all.end(), rng);
  for (const auto& [p, m] : all) {
    scene.points.push_back(p);
    scene.truth.push_back(m);
  }
  return scene;
}

}  // namespace hamilton::testing
