#pragma once
// Helpers of the solve tests: a small test body built from core types, random poses, marker
// trajectories from forward kinematics, rotation errors.

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/skeleton.h"
#include "core/trajectories.h"

namespace hamilton::testing {

// A 16-segment body (pelvis root; spine, chest, neck, head; per side upper arm, forearm, hand,
// thigh, shank, foot), every segment with 3 non-collinear markers, except `head` which has none
// of its own but whose child `head_top` carries 3 (so the neck-head split is undetermined), and
// `hand_r_fingers`, a leaf with no marker below it at all.
inline Skeleton TestSkeleton() {
  Skeleton sk;
  sk.name = "test_body";
  auto seg = [&](const std::string& name, int parent, Eigen::Vector3d offset) {
    sk.segments.push_back({name, parent, offset});
    return static_cast<int>(sk.segments.size()) - 1;
  };
  auto markers3 = [&](int segment, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c) {
    const std::string& n = sk.segments[segment].name;
    sk.markers.push_back({n + "_m1", segment, a, 1.0});
    sk.markers.push_back({n + "_m2", segment, b, 1.0});
    sk.markers.push_back({n + "_m3", segment, c, 1.0});
  };
  using V = Eigen::Vector3d;
  const int pelvis = seg("pelvis", -1, V(0.0, 0.0, 1.0));
  markers3(pelvis, V(-0.12, 0.05, 0.05), V(0.12, 0.05, 0.05), V(0.0, -0.1, 0.08));
  const int spine = seg("spine", pelvis, V(0.0, 0.0, 0.12));
  markers3(spine, V(0.0, -0.1, 0.1), V(0.08, 0.05, 0.1), V(-0.08, 0.05, 0.1));
  const int chest = seg("chest", spine, V(0.0, 0.0, 0.2));
  markers3(chest, V(0.0, 0.1, 0.15), V(0.15, -0.05, 0.2), V(-0.15, -0.05, 0.2));
  const int neck = seg("neck", chest, V(0.0, 0.0, 0.25));
  markers3(neck, V(0.0, -0.05, 0.05), V(0.04, 0.03, 0.06), V(-0.04, 0.03, 0.03));
  const int head = seg("head", neck, V(0.0, 0.0, 0.1));
  const int head_top = seg("head_top", head, V(0.0, 0.0, 0.1));
  markers3(head_top, V(0.08, 0.0, 0.05), V(-0.08, 0.0, 0.05), V(0.0, 0.1, 0.08));
  for (const double side : {1.0, -1.0}) {
    const std::string s = side > 0 ? "_l" : "_r";
    const int upper = seg("upperarm" + s, chest, V(-side * 0.2, 0.0, 0.2));
    markers3(upper, V(-side * 0.15, 0.05, 0.0), V(-side * 0.25, -0.05, 0.02),
             V(-side * 0.2, 0.0, 0.06));
    const int fore = seg("forearm" + s, upper, V(-side * 0.3, 0.0, 0.0));
    markers3(fore, V(-side * 0.1, 0.04, 0.0), V(-side * 0.25, -0.04, 0.0),
             V(-side * 0.2, 0.0, 0.05));
    const int hand = seg("hand" + s, fore, V(-side * 0.27, 0.0, 0.0));
    markers3(hand, V(-side * 0.05, 0.03, 0.0), V(-side * 0.1, -0.03, 0.0),
             V(-side * 0.08, 0.0, 0.03));
    if (side < 0) seg("hand_r_fingers", hand, V(0.1, 0.0, 0.0));
    const int thigh = seg("thigh" + s, pelvis, V(-side * 0.1, 0.0, -0.05));
    markers3(thigh, V(-side * 0.08, 0.0, -0.2), V(0.0, 0.07, -0.3), V(0.0, -0.06, -0.15));
    const int shank = seg("shank" + s, thigh, V(0.0, 0.0, -0.42));
    markers3(shank, V(-side * 0.06, 0.0, -0.2), V(0.0, 0.06, -0.1), V(0.0, -0.05, -0.3));
    const int foot = seg("foot" + s, shank, V(0.0, 0.0, -0.4));
    markers3(foot, V(0.0, -0.05, -0.02), V(0.0, 0.15, -0.05), V(-side * 0.04, 0.1, -0.04));
  }
  return sk;
}

// A uniformly random rotation axis with an angle uniform in [0, max_angle_rad].
inline Eigen::Quaterniond RandomRotation(std::mt19937& rng, double max_angle_rad) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, max_angle_rad);
  const Eigen::Vector3d axis = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(uniform(rng), axis));
}

// Random joint rotations (root up to 180 degrees, others up to max_angle_rad) and a translation
// near the rest position.
inline SkeletonPose RandomPose(const Skeleton& skeleton, std::mt19937& rng,
                               double max_angle_rad = 0.8) {
  SkeletonPose pose = SkeletonPose::Rest(skeleton);
  std::uniform_real_distribution<double> shift(-0.5, 0.5);
  pose.root_translation += Eigen::Vector3d(shift(rng), shift(rng), 0.2 * shift(rng));
  pose.rotations[0] = RandomRotation(rng, M_PI);
  for (size_t s = 1; s < pose.rotations.size(); ++s)
    pose.rotations[s] = RandomRotation(rng, max_angle_rad);
  return pose;
}

// Geodesic angle between two rotations, radians.
inline double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.normalized().angularDistance(b.normalized());
}

// Skeleton marker positions of `pose` with isotropic Gaussian noise (sigma_m per axis, metres).
inline std::vector<Eigen::Vector3d> Observe(const Skeleton& skeleton, const SkeletonPose& pose,
                                            std::mt19937& rng, double sigma_m = 0.0) {
  std::vector<Eigen::Vector3d> p = MarkerPositions(skeleton, pose);
  std::normal_distribution<double> noise(0.0, 1.0);
  if (sigma_m > 0.0)
    for (Eigen::Vector3d& x : p) x += sigma_m * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  return p;
}

// Trajectories labelled with the skeleton's marker names, one frame per pose.
inline MarkerTrajectories Trajectories(const Skeleton& skeleton,
                                       const std::vector<SkeletonPose>& poses, std::mt19937& rng,
                                       double sigma_m = 0.0, double rate_hz = 240.0) {
  MarkerTrajectories t;
  t.rate_hz = rate_hz;
  for (const MarkerAttachment& m : skeleton.markers) t.labels.push_back(m.name);
  t.Resize(static_cast<int>(poses.size()));
  for (size_t f = 0; f < poses.size(); ++f) {
    const std::vector<Eigen::Vector3d> p = Observe(skeleton, poses[f], rng, sigma_m);
    for (size_t m = 0; m < p.size(); ++m)
      t.Set(static_cast<int>(f), static_cast<int>(m), p[m], 0.0f);
  }
  return t;
}

// A smooth motion: each joint turns about a fixed random axis by a sinusoid of random phase.
inline std::vector<SkeletonPose> SmoothMotion(const Skeleton& skeleton, int frames,
                                              std::mt19937& rng, double amplitude_rad = 0.7,
                                              double rate_hz = 240.0) {
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  const size_t n = skeleton.segments.size();
  std::vector<Eigen::Vector3d> axes(n);
  std::vector<double> phases(n);
  for (size_t s = 0; s < n; ++s) {
    axes[s] = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
    phases[s] = phase(rng);
  }
  std::vector<SkeletonPose> poses;
  for (int f = 0; f < frames; ++f) {
    const double t = f / rate_hz;
    SkeletonPose pose = SkeletonPose::Rest(skeleton);
    pose.root_translation +=
        Eigen::Vector3d(1.2 * t, 0.1 * std::sin(3.0 * t), 0.02 * std::sin(9.0 * t));
    for (size_t s = 0; s < n; ++s) {
      const double angle =
          (s == 0 ? 2.0 : 1.0) * amplitude_rad * std::sin(2.0 * M_PI * 1.3 * t + phases[s]);
      pose.rotations[s] = Eigen::Quaterniond(Eigen::AngleAxisd(angle, axes[s]));
    }
    poses.push_back(pose);
  }
  return poses;
}

}  // namespace hamilton::testing
