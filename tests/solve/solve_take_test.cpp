#include "solve/solve_take.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "core/io/text_io.h"
#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;
// With the priors weakened (WeakPriors) the solution from exact markers is exact to round-off and
// convergence tolerance.
constexpr double kExactTolerance = 0.005 * kDeg;
// With the default priors the temporal prior lags by a few percent of a frame's acceleration and
// the rest prior biases by s^2 / (s^2 + n L^2) of the joint angle; the test body's hands carry
// three markers 3-10 cm from the wrist, the weakest here.
constexpr double kDefaultBiasTolerance = 0.5 * kDeg;

SolveOptions WeakPriors() {
  SolveOptions options;
  options.ik.rotation_prior_m_per_rad = 1e-5;
  options.ik.rest_prior_m_per_rad = 1e-5;
  return options;
}

bool WellDetermined(const std::string& name) {
  return name != "head" && name != "head_top" && name != "hand_r_fingers";
}

double MaxJointError(const Skeleton& skeleton, const std::vector<SkeletonPose>& solved,
                     const std::vector<SkeletonPose>& truth) {
  double worst = 0.0;
  for (size_t f = 0; f < truth.size(); ++f)
    for (size_t s = 0; s < skeleton.segments.size(); ++s)
      if (WellDetermined(skeleton.segments[s].name))
        worst =
            std::max(worst, testing::AngleBetween(solved[f].rotations[s], truth[f].rotations[s]));
  return worst;
}

TEST(SolveOptions, DefaultsAreValid) {
  EXPECT_EQ(SolveOptions().Check(), "");
  SolveOptions bad;
  bad.first_frame_max_iterations = 0;
  EXPECT_NE(bad.Check(), "");
}

TEST(SolveTake, TracksASmoothMotionFromExactMarkers) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(41);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 240, rng);
  const MarkerTrajectories trajectories = testing::Trajectories(skeleton, truth, rng);
  const TakeSolution solution = SolveTake(skeleton, trajectories, WeakPriors());
  ASSERT_EQ(solution.poses.size(), truth.size());
  EXPECT_EQ(solution.summary.frames, 240);
  EXPECT_EQ(solution.summary.solved_frames, 240);
  EXPECT_TRUE(solution.summary.unmatched_markers.empty());
  EXPECT_LT(solution.summary.marker_rmse_mm, 1e-4);
  EXPECT_LT(MaxJointError(skeleton, solution.poses, truth), kExactTolerance);
  for (size_t f = 0; f < truth.size(); ++f)
    EXPECT_MATRIX_NEAR(solution.poses[f].root_translation, truth[f].root_translation, 1e-7);
  EXPECT_GT(solution.summary.fps, 0.0);
  EXPECT_GT(solution.summary.cpu_fps, 0.0);
}

TEST(SolveTake, DefaultPriorsBiasLittleAndConvergeFast) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(41);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 240, rng);
  const TakeSolution solution = SolveTake(skeleton, testing::Trajectories(skeleton, truth, rng));
  EXPECT_LT(MaxJointError(skeleton, solution.poses, truth), kDefaultBiasTolerance);
  EXPECT_LT(solution.summary.marker_rmse_mm, 0.1);
  // Predicted warm starts converge in a couple of iterations.
  EXPECT_LT(solution.summary.mean_iterations, 4.0);
  std::cerr << solution.summary.Format();
}

TEST(SolveTake, NoisyMarkersStayWithinTheNoise) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(42);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 120, rng);
  const double sigma = 0.0005;
  const MarkerTrajectories trajectories = testing::Trajectories(skeleton, truth, rng, sigma);
  const TakeSolution solution = SolveTake(skeleton, trajectories);
  double sum_sq = 0.0;
  int n = 0;
  for (size_t f = 0; f < truth.size(); ++f)
    for (size_t s = 0; s < skeleton.segments.size(); ++s)
      if (WellDetermined(skeleton.segments[s].name)) {
        const double e =
            testing::AngleBetween(solution.poses[f].rotations[s], truth[f].rotations[s]);
        sum_sq += e * e;
        ++n;
      }
  EXPECT_LT(std::sqrt(sum_sq / n) / kDeg, 0.7);
  EXPECT_LT(solution.summary.marker_rmse_mm, 1.8 * sigma * 1e3);
  EXPECT_GT(solution.summary.marker_rmse_mm, 0.4 * sigma * 1e3);
}

TEST(SolveTake, IgnoresUnknownLabelsAndBridgesFramesWithoutMarkers) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(43);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 60, rng);
  MarkerTrajectories exact = testing::Trajectories(skeleton, truth, rng);
  // Add an unlabelled trajectory and drop one skeleton marker from the file altogether.
  MarkerTrajectories t;
  t.rate_hz = exact.rate_hz;
  t.labels = exact.labels;
  t.labels.erase(t.labels.begin() + 4);
  t.labels.push_back("*17");
  t.Resize(exact.num_frames);
  for (int f = 0; f < exact.num_frames; ++f) {
    int out = 0;
    for (int m = 0; m < exact.num_markers(); ++m)
      if (m != 4) t.Set(f, out++, exact.At(f, m), 0.0f);
    t.Set(f, out, Eigen::Vector3d(5, 5, 5), 0.0f);
  }
  // Frames 0-4 and 30-31 have no markers at all.
  for (int f : {0, 1, 2, 3, 4, 30, 31})
    for (int m = 0; m < t.num_markers(); ++m) t.Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f);

  const TakeSolution solution = SolveTake(skeleton, t, WeakPriors());
  EXPECT_EQ(solution.summary.solved_frames, 60 - 7);
  ASSERT_EQ(solution.summary.unmatched_markers.size(), 1u);
  EXPECT_EQ(solution.summary.unmatched_markers[0], skeleton.markers[4].name);
  ASSERT_EQ(solution.summary.ignored_labels.size(), 1u);
  EXPECT_EQ(solution.summary.ignored_labels[0], "*17");
  EXPECT_FALSE(solution.frames[30].solved);
  // Frames before the first solved one take its pose; gaps hold the previous pose.
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    EXPECT_EQ(solution.poses[0].rotations[s].coeffs(), solution.poses[5].rotations[s].coeffs());
    EXPECT_EQ(solution.poses[31].rotations[s].coeffs(), solution.poses[29].rotations[s].coeffs());
  }
  std::vector<SkeletonPose> solved(solution.poses.begin() + 32, solution.poses.end());
  std::vector<SkeletonPose> expected(truth.begin() + 32, truth.end());
  EXPECT_LT(MaxJointError(skeleton, solved, expected), kExactTolerance);
}

TEST(KeepHemisphere, FlipsQuaternionsIntoTheirPredecessorsHemisphere) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(44);
  std::vector<SkeletonPose> poses = testing::SmoothMotion(skeleton, 50, rng, 1.5);
  std::vector<SkeletonPose> original = poses;
  std::uniform_int_distribution<int> coin(0, 1);
  for (SkeletonPose& p : poses)
    for (Eigen::Quaterniond& q : p.rotations)
      if (coin(rng)) q.coeffs() = -q.coeffs();
  KeepHemisphere(poses);
  for (size_t f = 0; f < poses.size(); ++f)
    for (size_t s = 0; s < skeleton.segments.size(); ++s) {
      const Eigen::Quaterniond& q = poses[f].rotations[s];
      if (f == 0)
        EXPECT_GE(q.w(), 0.0);
      else
        EXPECT_GE(q.coeffs().dot(poses[f - 1].rotations[s].coeffs()), 0.0);
      EXPECT_LT(testing::AngleBetween(q, original[f].rotations[s]), 1e-12);
    }
}

// The solved take through joints.csv: continuous quaternions survive the round trip.
TEST(SolveTake, JointsCsvKeepsTheHemisphereContinuity) {
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(45);
  // Large root rotations (up to 2 x 2.5 rad) make w change sign along the way.
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 240, rng, 2.5);
  const TakeSolution solution =
      SolveTake(skeleton, testing::Trajectories(skeleton, truth, rng), WeakPriors());
  JointsTake take;
  for (const Segment& s : skeleton.segments) take.segments.push_back(s.name);
  take.poses = solution.poses;
  const std::filesystem::path path = testing::TempDir() / "joints.csv";
  WriteJointsCsv(path, take);
  const JointsTake read = ReadJointsCsv(path);
  ASSERT_EQ(read.poses.size(), truth.size());
  ASSERT_EQ(read.segments, take.segments);
  bool root_w_changed_sign = false;
  for (size_t f = 1; f < read.poses.size(); ++f) {
    for (size_t s = 0; s < skeleton.segments.size(); ++s)
      EXPECT_GE(read.poses[f].rotations[s].coeffs().dot(read.poses[f - 1].rotations[s].coeffs()),
                0.0);
    root_w_changed_sign |= read.poses[f].rotations[0].w() * read.poses[f - 1].rotations[0].w() < 0;
    EXPECT_MATRIX_NEAR(read.poses[f].root_translation, solution.poses[f].root_translation, 1e-9);
  }
  EXPECT_TRUE(root_w_changed_sign) << "the test motion should cross w = 0";
  EXPECT_LT(MaxJointError(skeleton, read.poses, truth), kExactTolerance);
}

}  // namespace
}  // namespace hamilton
