#pragma once
// Labelled trajectories with known labels for the swap and confidence tests: the synthetic
// humanoid walking, its markers with Gaussian noise, and two labels on different segments that
// each have at least two other markers (so the segment's rigidity can tell them apart).

#include <random>
#include <utility>

#include "core/skeleton.h"
#include "core/trajectories.h"
#include "synthetic/humanoid.h"
#include "synthetic/motion.h"

namespace hamilton::testing {

struct LabelledWalk {
  Humanoid humanoid;
  MarkerTrajectories truth;  // noisy, every sample valid
  int label_a = -1, label_b = -1;
};

inline LabelledWalk MakeLabelledWalk(int frames, double noise_m, unsigned seed) {
  LabelledWalk walk;
  WalkOptions options;
  HumanoidOptions humanoid_options;
  humanoid_options.root_xy = WalkStartXy(options);
  walk.humanoid = MakeHumanoid(humanoid_options);
  const Skeleton& skeleton = walk.humanoid.skeleton;
  const std::vector<SkeletonPose> poses = GenerateWalk(walk.humanoid, options, 120.0, frames);
  MarkerTrajectories& t = walk.truth;
  t.rate_hz = 120.0;
  for (const MarkerAttachment& m : skeleton.markers) t.labels.push_back(m.name);
  t.Resize(frames);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, noise_m);
  for (int f = 0; f < frames; ++f) {
    const std::vector<Eigen::Vector3d> p = MarkerPositions(skeleton, poses[f]);
    for (size_t m = 0; m < p.size(); ++m)
      t.Set(f, static_cast<int>(m), p[m] + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
            0.001f);
  }
  std::vector<int> per_segment(skeleton.segments.size(), 0);
  for (const MarkerAttachment& m : skeleton.markers) ++per_segment[m.segment];
  for (int m = 0; m < static_cast<int>(skeleton.markers.size()); ++m) {
    const int segment = skeleton.markers[m].segment;
    if (per_segment[segment] < 3) continue;
    if (walk.label_a < 0) {
      walk.label_a = m;
    } else if (segment != skeleton.markers[walk.label_a].segment) {
      walk.label_b = m;
      break;
    }
  }
  return walk;
}

}  // namespace hamilton::testing
