#pragma once
// A synthetic walk for the model gap-fill tests: the humanoid of synthetic/humanoid.h walking
// (synthetic/motion.h), its markers measured with Gaussian noise, the truth beside them.

#include <random>
#include <vector>

#include "core/skeleton.h"
#include "core/trajectories.h"
#include "synthetic/humanoid.h"
#include "synthetic/motion.h"

namespace hamilton::testing {

struct SyntheticWalk {
  Humanoid humanoid;
  MarkerTrajectories truth;     // noise-free marker positions
  MarkerTrajectories measured;  // truth + N(0, sigma_m^2) per axis, residual 0.5 mm
};

// `frames` frames at rate_hz of the procedural walk, starting in motion (no T-pose).
inline SyntheticWalk MakeSyntheticWalk(int frames, double rate_hz, double sigma_m, unsigned seed) {
  WalkOptions walk;
  walk.tpose_s = 0.0;
  walk.blend_s = 0.05;
  HumanoidOptions body;
  body.root_xy = WalkStartXy(walk);
  SyntheticWalk out{MakeHumanoid(body), {}, {}};
  const Skeleton& skeleton = out.humanoid.skeleton;
  const std::vector<SkeletonPose> poses = GenerateWalk(out.humanoid, walk, rate_hz, frames);
  out.truth.rate_hz = rate_hz;
  for (const MarkerAttachment& m : skeleton.markers) out.truth.labels.push_back(m.name);
  out.truth.Resize(frames);
  out.measured = out.truth;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (int f = 0; f < frames; ++f) {
    const std::vector<Eigen::Vector3d> p = MarkerPositions(skeleton, poses[f]);
    for (int m = 0; m < out.truth.num_markers(); ++m) {
      out.truth.Set(f, m, p[m], 0.0005f, 3);
      const Eigen::Vector3d n(noise(rng), noise(rng), noise(rng));
      out.measured.Set(f, m, p[m] + sigma_m * n, 0.0005f, 3);
    }
  }
  return out;
}

inline int LabelIndex(const MarkerTrajectories& t, const std::string& label) {
  for (int m = 0; m < t.num_markers(); ++m)
    if (t.labels[m] == label) return m;
  return -1;
}

}  // namespace hamilton::testing
