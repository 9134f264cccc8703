#include "solve/ik_problem.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "solve/initial_pose.h"
#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

bool WellDetermined(const std::string& name) {
  // head / head_top: the head has no markers of its own, so its twist and its child's rotation
  // trade off; hand_r_fingers carries no marker below it.
  return name != "head" && name != "head_top" && name != "hand_r_fingers";
}

// Exact recovery from a warm start far from the truth: the rotation prior toward the warm start
// biases the solution by about s^2 / (lambda + s^2) times the distance (s the prior stiffness,
// lambda the markers' curvature, ~1e-2 m^2 here), so these tests weaken it below the default.
IkOptions ExactOptions() {
  IkOptions options;
  options.rotation_prior_m_per_rad = 1e-5;
  options.rest_prior_m_per_rad = 1e-5;
  return options;
}

// A perturbed copy of `pose` (each rotation off by up to max_angle_rad, translation by 5 cm).
SkeletonPose Perturbed(const SkeletonPose& pose, std::mt19937& rng, double max_angle_rad) {
  SkeletonPose p = pose;
  p.root_translation += Eigen::Vector3d(0.05, -0.03, 0.02);
  for (Eigen::Quaterniond& q : p.rotations) q = q * testing::RandomRotation(rng, max_angle_rad);
  return p;
}

TEST(IkOptions, DefaultsAreValidAndBadValuesAreNamed) {
  EXPECT_EQ(IkOptions().Check(), "");
  IkOptions bad;
  bad.loss_scale_m = 0.0;
  EXPECT_NE(bad.Check().find("loss_scale_m"), std::string::npos);
  bad = IkOptions();
  bad.max_iterations = 0;
  EXPECT_NE(bad.Check().find("max_iterations"), std::string::npos);
  EXPECT_THROW(IkProblem(testing::TestSkeleton(), bad), std::invalid_argument);
}

TEST(IkProblem, DrivenSegmentsAreThoseWithMarkersBelow) {
  const Skeleton skeleton = testing::TestSkeleton();
  const IkProblem ik(skeleton, IkOptions());
  for (size_t s = 0; s < skeleton.segments.size(); ++s)
    EXPECT_EQ(ik.driven_segments()[s], skeleton.segments[s].name != "hand_r_fingers")
        << skeleton.segments[s].name;
}

TEST(IkProblem, RecoversRandomPosesFromExactMarkers) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkProblem ik(skeleton, ExactOptions());
  std::mt19937 rng(31);
  for (int trial = 0; trial < 10; ++trial) {
    const SkeletonPose truth = testing::RandomPose(skeleton, rng);
    const std::vector<Eigen::Vector3d> observed = testing::Observe(skeleton, truth, rng);
    SkeletonPose pose = Perturbed(truth, rng, 20 * kDeg);
    const IkFrameSummary summary = ik.Solve(observed, pose, 200);
    ASSERT_TRUE(summary.solved);
    EXPECT_EQ(summary.visible_markers, static_cast<int>(skeleton.markers.size()));
    EXPECT_LT(summary.marker_rmse_m, 1e-7);
    EXPECT_MATRIX_NEAR(pose.root_translation, truth.root_translation, 1e-7);
    for (size_t s = 0; s < skeleton.segments.size(); ++s) {
      if (!WellDetermined(skeleton.segments[s].name)) continue;
      EXPECT_LT(testing::AngleBetween(pose.rotations[s], truth.rotations[s]), 1e-4 * kDeg)
          << skeleton.segments[s].name;
    }
    // The head's and head_top's composition is determined even though the split is not.
    const int head = *skeleton.FindSegment("head"), top = *skeleton.FindSegment("head_top");
    EXPECT_LT(testing::AngleBetween(pose.rotations[head] * pose.rotations[top],
                                    truth.rotations[head] * truth.rotations[top]),
              1e-4 * kDeg);
  }
}

TEST(IkProblem, StartsFromTheRigidFitInitialPose) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkProblem ik(skeleton, ExactOptions());
  std::mt19937 rng(32);
  const SkeletonPose truth = testing::RandomPose(skeleton, rng, 1.2);
  const std::vector<Eigen::Vector3d> observed = testing::Observe(skeleton, truth, rng);
  SkeletonPose pose = InitialPose(skeleton, observed);
  const IkFrameSummary summary = ik.Solve(observed, pose, 200);
  ASSERT_TRUE(summary.solved);
  EXPECT_LT(summary.marker_rmse_m, 1e-7);
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    if (!WellDetermined(skeleton.segments[s].name)) continue;
    EXPECT_LT(testing::AngleBetween(pose.rotations[s], truth.rotations[s]), 1e-4 * kDeg)
        << skeleton.segments[s].name;
  }
}

// With noise sigma per axis and a segment's markers at lever arm L from its joint, the rotation
// error is of order sigma / L; the marker residual RMS is about sigma * sqrt(3 (1 - p / n)).
TEST(IkProblem, NoisyMarkersGiveErrorsConsistentWithTheNoise) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkProblem ik(skeleton, ExactOptions());  // the noise alone, no temporal prior
  std::mt19937 rng(33);
  const double sigma = 0.0005;
  double sum_sq = 0.0, worst = 0.0, rmse_sq = 0.0;
  int count = 0;
  const int trials = 20;
  for (int trial = 0; trial < trials; ++trial) {
    const SkeletonPose truth = testing::RandomPose(skeleton, rng);
    const std::vector<Eigen::Vector3d> observed = testing::Observe(skeleton, truth, rng, sigma);
    SkeletonPose pose = Perturbed(truth, rng, 10 * kDeg);
    const IkFrameSummary summary = ik.Solve(observed, pose, 200);
    rmse_sq += summary.marker_rmse_m * summary.marker_rmse_m;
    for (size_t s = 0; s < skeleton.segments.size(); ++s) {
      if (!WellDetermined(skeleton.segments[s].name)) continue;
      const double e = testing::AngleBetween(pose.rotations[s], truth.rotations[s]);
      sum_sq += e * e;
      worst = std::max(worst, e);
      ++count;
    }
  }
  const double rmse_deg = std::sqrt(sum_sq / count) / kDeg;
  // Lever arms here are 4-30 cm: sigma / L is 0.1-0.7 degrees.
  EXPECT_LT(rmse_deg, 0.7);
  EXPECT_GT(rmse_deg, 0.02);  // noise does show
  EXPECT_LT(worst / kDeg, 3.0);
  const double marker_rmse = std::sqrt(rmse_sq / trials);
  EXPECT_GT(marker_rmse, 0.4 * sigma);
  EXPECT_LT(marker_rmse, 1.8 * sigma);
}

TEST(IkProblem, MissingMarkersAreLeftOut) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkProblem ik(skeleton, ExactOptions());
  std::mt19937 rng(34);
  const SkeletonPose truth = testing::RandomPose(skeleton, rng);
  std::vector<Eigen::Vector3d> observed = testing::Observe(skeleton, truth, rng);
  // Drop one marker of most segments (each keeps two, plus its children's markers), and put a
  // wildly wrong value in one of them: it must not count.
  int dropped = 0;
  for (size_t m = 0; m < skeleton.markers.size(); m += 3, ++dropped) observed[m].setConstant(NAN);
  SkeletonPose pose = Perturbed(truth, rng, 5 * kDeg);
  IkFrameSummary summary = ik.Solve(observed, pose, 200);
  ASSERT_TRUE(summary.solved);
  EXPECT_EQ(summary.visible_markers, static_cast<int>(skeleton.markers.size()) - dropped);
  EXPECT_LT(summary.marker_rmse_m, 1e-7);
  for (const char* name : {"pelvis", "spine", "chest", "thigh_l", "shank_r", "upperarm_l"}) {
    const int s = *skeleton.FindSegment(name);
    EXPECT_LT(testing::AngleBetween(pose.rotations[s], truth.rotations[s]), 1e-3 * kDeg) << name;
  }
  // The markers come back in the next frame: the problem reinstates their residuals.
  observed = testing::Observe(skeleton, truth, rng);
  pose = Perturbed(truth, rng, 5 * kDeg);
  summary = ik.Solve(observed, pose, 200);
  EXPECT_EQ(summary.visible_markers, static_cast<int>(skeleton.markers.size()));
  EXPECT_LT(summary.marker_rmse_m, 1e-7);
}

TEST(IkProblem, TooFewMarkersLeaveThePoseUnchanged) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkProblem ik(skeleton, IkOptions());
  std::mt19937 rng(35);
  const SkeletonPose truth = testing::RandomPose(skeleton, rng);
  std::vector<Eigen::Vector3d> observed = testing::Observe(skeleton, truth, rng);
  for (size_t m = 2; m < observed.size(); ++m) observed[m].setConstant(NAN);
  SkeletonPose pose = SkeletonPose::Rest(skeleton);
  const IkFrameSummary summary = ik.Solve(observed, pose);
  EXPECT_FALSE(summary.solved);
  EXPECT_EQ(summary.visible_markers, 2);
  EXPECT_MATRIX_NEAR(pose.root_translation, SkeletonPose::Rest(skeleton).root_translation, 0.0);
}

// With the default priors and a warm start one degree off (a frame's motion), the bias stays well
// below the bars (the test body's hands, markers 3-10 cm from the wrist, are the weakest).
TEST(IkProblem, DefaultPriorBiasIsSmall) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkProblem ik(skeleton, IkOptions());
  std::mt19937 rng(38);
  const SkeletonPose truth = testing::RandomPose(skeleton, rng);
  SkeletonPose pose = Perturbed(truth, rng, 1 * kDeg);
  const IkFrameSummary summary = ik.Solve(testing::Observe(skeleton, truth, rng), pose, 200);
  EXPECT_LT(summary.marker_rmse_m, 1e-4);
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    if (!WellDetermined(skeleton.segments[s].name)) continue;
    EXPECT_LT(testing::AngleBetween(pose.rotations[s], truth.rotations[s]), 0.5 * kDeg)
        << skeleton.segments[s].name;
  }
}

TEST(IkProblem, UnobservedSegmentsStayAtTheWarmStart) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkProblem ik(skeleton, IkOptions());
  std::mt19937 rng(36);
  const SkeletonPose truth = testing::RandomPose(skeleton, rng);
  SkeletonPose pose = Perturbed(truth, rng, 5 * kDeg);
  const int fingers = *skeleton.FindSegment("hand_r_fingers");
  const Eigen::Quaterniond start = pose.rotations[fingers];
  ik.Solve(testing::Observe(skeleton, truth, rng), pose, 200);
  EXPECT_LT(testing::AngleBetween(pose.rotations[fingers], start), 1e-12);
}

TEST(IkProblem, RobustLossResistsAMislabelledMarker) {
  const Skeleton skeleton = testing::TestSkeleton();
  IkOptions options;
  options.loss = IkLoss::kCauchy;
  options.loss_scale_m = 0.01;
  IkProblem ik(skeleton, options);
  std::mt19937 rng(37);
  const SkeletonPose truth = testing::RandomPose(skeleton, rng);
  std::vector<Eigen::Vector3d> observed = testing::Observe(skeleton, truth, rng);
  const int lasi = 0;  // a pelvis marker 20 cm off
  observed[lasi] += Eigen::Vector3d(0.2, 0.0, 0.0);
  SkeletonPose pose = Perturbed(truth, rng, 3 * kDeg);
  ik.Solve(observed, pose, 200);
  EXPECT_LT(testing::AngleBetween(pose.rotations[0], truth.rotations[0]), 0.5 * kDeg);
}

}  // namespace
}  // namespace hamilton
