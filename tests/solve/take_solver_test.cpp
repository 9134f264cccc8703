// TakeSolver: fed a take in chunks of any size it gives SolveTake's poses, frame summaries and
// summary bit for bit (the warm start, its extrapolation, the held poses of a gap, the frames
// before the first solvable one and the quaternion hemisphere all cross chunk boundaries).

#include "solve/take_solver.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/core/trajectories_testing.h"
#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// A noisy take with no marker in frames 0-4 (before the first solvable frame) and 30-31 (a gap),
// those of them that it has.
MarkerTrajectories TakeWithGaps(const Skeleton& skeleton, int frames) {
  std::mt19937 rng(71);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, frames, rng);
  MarkerTrajectories t = testing::Trajectories(skeleton, truth, rng, 0.0005);
  for (int f : {0, 1, 2, 3, 4, 30, 31})
    for (int m = 0; m < t.num_markers() && f < frames; ++m)
      t.Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f);
  return t;
}

struct Chunked {
  std::vector<SkeletonPose> poses;
  std::vector<IkFrameSummary> frames;
  SolveSummary summary;
};

Chunked SolveInChunks(const Skeleton& skeleton, const MarkerTrajectories& t, int chunk) {
  TakeSolver solver(skeleton, t.labels);
  Chunked out;
  for (int f = 0; f < t.num_frames; f += chunk) {
    solver.Solve(testing::Frames(t, f, std::min(chunk, t.num_frames - f)), &out.poses, &out.frames);
    EXPECT_LE(out.poses.size(), static_cast<size_t>(f + chunk));
    EXPECT_EQ(out.poses.size(), out.frames.size());
  }
  out.summary = solver.Finish(&out.poses, &out.frames);
  return out;
}

void ExpectSamePoses(const std::vector<SkeletonPose>& a, const std::vector<SkeletonPose>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].root_translation, b[f].root_translation) << "frame " << f;
    ASSERT_EQ(a[f].rotations.size(), b[f].rotations.size());
    for (size_t s = 0; s < a[f].rotations.size(); ++s)
      EXPECT_EQ(a[f].rotations[s].coeffs(), b[f].rotations[s].coeffs()) << "frame " << f;
  }
}

TEST(TakeSolver, ChunksGiveSolveTakesResultBitForBit) {
  const Skeleton skeleton = testing::TestSkeleton();
  const MarkerTrajectories t = TakeWithGaps(skeleton, 70);
  const TakeSolution whole = SolveTake(skeleton, t);
  ASSERT_EQ(whole.summary.solved_frames, 70 - 7);
  for (int chunk : {1, 3, 7, 32}) {
    SCOPED_TRACE("chunks of " + std::to_string(chunk));
    const Chunked chunked = SolveInChunks(skeleton, t, chunk);
    ExpectSamePoses(chunked.poses, whole.poses);
    ASSERT_EQ(chunked.frames.size(), whole.frames.size());
    for (size_t f = 0; f < whole.frames.size(); ++f) {
      EXPECT_EQ(chunked.frames[f].solved, whole.frames[f].solved);
      EXPECT_EQ(chunked.frames[f].iterations, whole.frames[f].iterations);
      EXPECT_EQ(chunked.frames[f].final_cost, whole.frames[f].final_cost);
    }
    const SolveSummary& a = chunked.summary;
    const SolveSummary& b = whole.summary;
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.solved_frames, b.solved_frames);
    EXPECT_EQ(a.marker_rmse_mm, b.marker_rmse_mm);
    EXPECT_EQ(a.max_frame_marker_rmse_mm, b.max_frame_marker_rmse_mm);
    EXPECT_EQ(a.mean_final_cost, b.mean_final_cost);
    EXPECT_EQ(a.mean_iterations, b.mean_iterations);
    EXPECT_EQ(a.max_iterations, b.max_iterations);
    EXPECT_TRUE(a.iterations.empty());  // SolveTake's per-frame list grows with the take
  }
}

TEST(TakeSolver, FramesBeforeTheFirstSolvableOneAreHeldUntilItComes) {
  const Skeleton skeleton = testing::TestSkeleton();
  const MarkerTrajectories t = TakeWithGaps(skeleton, 12);
  TakeSolver solver(skeleton, t.labels);
  std::vector<SkeletonPose> poses;
  std::vector<IkFrameSummary> frames;
  solver.Solve(testing::Frames(t, 0, 4), &poses, &frames);
  EXPECT_TRUE(poses.empty());
  solver.Solve(testing::Frames(t, 4, 2), &poses, &frames);  // frame 5 is the first solvable one
  ASSERT_EQ(poses.size(), 6u);
  for (int f = 0; f < 5; ++f) {
    EXPECT_FALSE(frames[f].solved);
    EXPECT_EQ(poses[f].root_translation, poses[5].root_translation);
  }
  EXPECT_TRUE(frames[5].solved);
}

TEST(TakeSolver, ATakeWithNoSolvableFrameGivesItsFramesAtFinish) {
  const Skeleton skeleton = testing::TestSkeleton();
  const MarkerTrajectories t = TakeWithGaps(skeleton, 12);
  const MarkerTrajectories empty = testing::Frames(t, 0, 5);
  TakeSolver solver(skeleton, t.labels);
  std::vector<SkeletonPose> poses;
  std::vector<IkFrameSummary> frames;
  solver.Solve(empty, &poses, &frames);
  EXPECT_TRUE(poses.empty());
  const SolveSummary summary = solver.Finish(&poses, &frames);
  EXPECT_EQ(poses.size(), 5u);
  EXPECT_EQ(summary.frames, 5);
  EXPECT_EQ(summary.solved_frames, 0);
  ExpectSamePoses(poses, SolveTake(skeleton, empty).poses);
}

TEST(TakeSolver, RefusesAChunkOfOtherColumns) {
  const Skeleton skeleton = testing::TestSkeleton();
  MarkerTrajectories t = TakeWithGaps(skeleton, 8);
  TakeSolver solver(skeleton, t.labels);
  t.labels.pop_back();
  t.Resize(8);
  std::vector<SkeletonPose> poses;
  std::vector<IkFrameSummary> frames;
  EXPECT_THROW(solver.Solve(t, &poses, &frames), std::invalid_argument);
}

TEST(KeepHemisphereOf, FlipsIntoThePreviousHemisphere) {
  SkeletonPose previous, pose;
  previous.rotations = {Eigen::Quaterniond(0.0, 0.0, 0.0, 1.0)};
  pose.rotations = {Eigen::Quaterniond(0.1, 0.0, 0.0, -0.99).normalized()};
  KeepHemisphereOf(&previous, pose);
  EXPECT_GT(pose.rotations[0].z(), 0.0);
  EXPECT_LT(pose.rotations[0].w(), 0.0);
  KeepHemisphereOf(nullptr, pose);  // the first frame: w >= 0
  EXPECT_GT(pose.rotations[0].w(), 0.0);
}

}  // namespace
}  // namespace hamilton
