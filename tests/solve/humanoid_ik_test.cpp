// The bars of the solve stage on the synthetic humanoid (synthetic/humanoid.h, Plug-in Gait markers
// plus medial ones, 22 segments) walking for 2 s at 240 Hz, as the `small` preset does: markers
// from forward kinematics with 0.5 mm noise and some missing samples, joint-angle RMSE < 1 degree
// over the joints with markers on or below them, marker residual RMSE < 2 mm. Speed is measured by
// bench/pipeline_bench.cpp, not asserted here.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "solve/solve_take.h"
#include "synthetic/humanoid.h"
#include "synthetic/motion.h"
#include "tests/solve/solve_testing.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct Walk {
  Humanoid humanoid;
  std::vector<SkeletonPose> truth;
};

Walk MakeWalk(int frames) {
  WalkOptions walk;
  HumanoidOptions body;
  body.root_xy = WalkStartXy(walk);
  Walk w{MakeHumanoid(body), {}};
  w.truth = GenerateWalk(w.humanoid, walk, 240.0, frames);
  return w;
}

TEST(HumanoidIk, WalkWithNoiseMeetsTheBars) {
  const Walk walk = MakeWalk(480);
  const Skeleton& skeleton = walk.humanoid.skeleton;
  std::mt19937 rng(71);
  MarkerTrajectories trajectories = testing::Trajectories(skeleton, walk.truth, rng, 0.0005);
  // 2 % of the samples missing.
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  for (int f = 0; f < trajectories.num_frames; ++f)
    for (int m = 0; m < trajectories.num_markers(); ++m)
      if (uniform(rng) < 0.02) trajectories.Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f);

  const TakeSolution solution = SolveTake(skeleton, trajectories);
  std::vector<bool> observed(skeleton.segments.size(), false);
  for (const MarkerAttachment& m : skeleton.markers)
    for (int s = m.segment; s >= 0; s = skeleton.segments[s].parent) observed[s] = true;
  double sum_sq = 0.0, worst = 0.0;
  long n = 0;
  for (size_t f = 0; f < walk.truth.size(); ++f)
    for (size_t s = 0; s < skeleton.segments.size(); ++s) {
      if (!observed[s]) continue;  // the toes carry no marker
      const double e =
          testing::AngleBetween(solution.poses[f].rotations[s], walk.truth[f].rotations[s]);
      sum_sq += e * e;
      worst = std::max(worst, e);
      ++n;
    }
  const double rmse_deg = std::sqrt(sum_sq / n) / kDeg;
  std::cerr << solution.summary.Format() << "joint-angle RMSE " << rmse_deg << " deg, max "
            << worst / kDeg << " deg\n";
  EXPECT_LT(rmse_deg, 1.0);
  EXPECT_LT(solution.summary.marker_rmse_mm, 2.0);
  EXPECT_EQ(solution.summary.solved_frames, 480);
}

TEST(HumanoidIk, ExactMarkersGiveTheWellDeterminedJointsExactly) {
  const Walk walk = MakeWalk(240);
  const Skeleton& skeleton = walk.humanoid.skeleton;
  std::mt19937 rng(72);
  const TakeSolution solution =
      SolveTake(skeleton, testing::Trajectories(skeleton, walk.truth, rng));
  // Segments with 3 markers of their own and a parent chain that the markers fix: exact but for
  // the priors (solve/ik_problem.h).
  for (const char* name :
       {"pelvis", "thigh_l", "shank_l", "foot_l", "thigh_r", "shank_r", "foot_r"}) {
    const int s = *skeleton.FindSegment(name);
    double worst = 0.0;
    for (size_t f = 0; f < walk.truth.size(); ++f)
      worst = std::max(
          worst, testing::AngleBetween(solution.poses[f].rotations[s], walk.truth[f].rotations[s]));
    EXPECT_LT(worst, 0.05 * kDeg) << name;  // the priors bias by ~0.015 degrees
  }
  EXPECT_LT(solution.summary.marker_rmse_mm, 0.1);
}

}  // namespace
}  // namespace hamilton
