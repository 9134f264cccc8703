// SCoRE on a synthetic star-arc of a hip: markers of a pelvis and a thigh with Gaussian noise
// sigma, each segment's motion fitted to its markers (core/rigid_fit.h) as a functional trial
// gives it, and the centre against the true one within a bound propagated from sigma.
#include "solve/score_joint_centre.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "core/rigid_fit.h"
#include "core/rotation/conversions.h"
#include "tests/solve/score_testing.h"

namespace hamilton {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRad = kPi / 180.0;

struct Body {
  std::vector<Eigen::Vector3d> markers;  // in the segment's frame, metres
};

// Pelvis markers about its origin; the true hip centre in the pelvis frame; thigh markers in a
// thigh frame whose origin is the hip centre (so the centre in the child frame is 0).
const Body kPelvis{
    {{0.12, 0.09, 0.0}, {-0.12, 0.09, 0.0}, {0.05, -0.10, 0.03}, {-0.05, -0.10, 0.03}}};
const Eigen::Vector3d kHipInPelvis(0.08, 0.02, -0.09);
const Body kThigh{
    {{0.07, 0.0, -0.20}, {0.05, 0.0, -0.40}, {0.0, 0.06, -0.30}, {-0.04, 0.02, -0.38}}};

// Eight directions of a star, each an arc out to `amplitude_deg` and back in `steps` samples:
// the rotation axis in the pelvis's x-y plane (flexion, abduction and their mixes).
std::vector<Eigen::Quaterniond> StarArc(double amplitude_deg, int steps) {
  std::vector<Eigen::Quaterniond> out;
  for (int d = 0; d < 8; ++d) {
    const Eigen::Vector3d axis(std::cos(d * kPi / 4), std::sin(d * kPi / 4), 0.0);
    for (int s = 0; s < steps; ++s) {
      const double a = amplitude_deg * kRad * std::sin(kPi * s / (steps - 1));
      out.push_back(QuaternionFromAxisAngle(axis, a));
    }
  }
  return out;
}

std::vector<Eigen::Quaterniond> Hinge(double amplitude_deg, int steps) {
  std::vector<Eigen::Quaterniond> out;
  for (int s = 0; s < steps; ++s)
    out.push_back(QuaternionFromAxisAngle(Eigen::Vector3d::UnitX(),
                                          amplitude_deg * kRad * std::sin(2 * kPi * s / steps)));
  return out;
}

struct Trial {
  std::vector<Rigid3d> parent_fit, child_fit;  // fitted to noisy markers
  std::vector<Rigid3d> parent_true, child_true;
};

// The pelvis wobbles (a few degrees, centimetres) while the thigh follows `hip` relative to it.
Trial MakeTrial(const std::vector<Eigen::Quaterniond>& hip, double sigma_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma_m);
  Trial t;
  for (size_t f = 0; f < hip.size(); ++f) {
    const double phase = 0.05 * static_cast<double>(f);
    const Rigid3d world_from_pelvis(
        QuaternionFromAxisAngle(Eigen::Vector3d(0.3, 0.2, 1.0).normalized(),
                                0.05 * std::sin(phase)),
        Eigen::Vector3d(0.5 + 0.02 * std::sin(phase), -0.3, 0.9 + 0.01 * std::cos(phase)));
    const Rigid3d world_from_thigh = world_from_pelvis * Rigid3d(hip[f], kHipInPelvis);
    t.parent_true.push_back(world_from_pelvis);
    t.child_true.push_back(world_from_thigh);
    for (const auto& [body, pose, out] : {std::tuple{&kPelvis, world_from_pelvis, &t.parent_fit},
                                          std::tuple{&kThigh, world_from_thigh, &t.child_fit}}) {
      std::vector<Eigen::Vector3d> seen;
      for (const Eigen::Vector3d& m : body->markers)
        seen.push_back(pose * m + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
      out->push_back(*FitRigid(body->markers, seen));
    }
  }
  return t;
}

double CarriedPointSigma(const Body& body, const Eigen::Vector3d& point, double sigma) {
  return testing::CarriedPointSigma(body.markers, point, sigma);
}

double ParentCentreGain(const Trial& t) {
  return testing::ScoreCentreGain(t.parent_true, t.child_true, false);
}

double HingeCentreGain(const Trial& t) {
  return testing::ScoreCentreGain(t.parent_true, t.child_true, true);
}

TEST(ScoreJointCentre, StarArcFindsTheHipCentreWithinTheNoiseBound) {
  constexpr double kSigma = 0.001;  // 1 mm per marker coordinate
  const Trial t = MakeTrial(StarArc(30.0, 25), kSigma, 7);
  const ScoreSummary s = ScoreJointCentre(t.parent_fit, t.child_fit);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.frames, 200);
  const double sigma_b = std::hypot(CarriedPointSigma(kPelvis, kHipInPelvis, kSigma),
                                    CarriedPointSigma(kThigh, Eigen::Vector3d::Zero(), kSigma));
  // 4 sigma of the propagated error of the parent centre (a 3D norm), metres.
  const double bound = 4.0 * sigma_b * ParentCentreGain(t);
  const double error = (s.centre_in_parent - kHipInPelvis).norm();
  const double child_error = s.centre_in_child.norm();
  std::printf(
      "centre error %.3f mm (bound %.3f mm), in the child %.3f mm; residual %.3f mm RMS "
      "(per-frame sigma %.3f mm); ranges %.1f %.1f %.1f deg\n",
      error * 1e3, bound * 1e3, child_error * 1e3, s.residual_rms_mm, sigma_b * 1e3, s.range_deg[0],
      s.range_deg[1], s.range_deg[2]);
  EXPECT_LT(error, bound);
  EXPECT_LT(child_error, bound);
  // The residual is the two estimates' per-frame disagreement: about sqrt(3) sigma_b.
  EXPECT_LT(s.residual_rms_mm, 1.5 * std::sqrt(3.0) * sigma_b * 1e3);
  EXPECT_GT(s.residual_rms_mm, 0.3 * std::sqrt(3.0) * sigma_b * 1e3);
  // The star's arcs go 30 degrees each way about eight axes of a plane: 60 degrees peak to peak
  // along a star axis, 60 cos(22.5 deg) between two (the plane's principal axes are arbitrary).
  for (int k = 0; k < 2; ++k) {
    EXPECT_GT(s.range_deg[k], 60.0 * std::cos(22.5 * kRad) - 1.0);
    EXPECT_LT(s.range_deg[k], 61.0);
  }
  EXPECT_LT(s.range_deg[2], s.range_deg[1] / 5.0);  // the noise of the fits only
}

TEST(ScoreJointCentre, NoiseFreeMotionGivesTheCentreExactly) {
  const Trial t = MakeTrial(StarArc(25.0, 10), 0.0, 1);
  const ScoreSummary s = ScoreJointCentre(t.parent_true, t.child_true);
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_LT((s.centre_in_parent - kHipInPelvis).norm(), 1e-12);
  EXPECT_LT(s.residual_rms_mm, 1e-9);
}

TEST(ScoreJointCentre, RefusesAHingeStillnessAndTooFewFrames) {
  const Trial hinge_trial = MakeTrial(Hinge(40.0, 100), 0.0005, 2);
  const ScoreSummary hinge = ScoreJointCentre(hinge_trial.parent_fit, hinge_trial.child_fit);
  EXPECT_FALSE(hinge.ok);
  EXPECT_NEAR(hinge.range_deg[0], 80.0, 1.0);
  EXPECT_NE(hinge.message.find("too little motion"), std::string::npos) << hinge.message;

  const Trial still =
      MakeTrial(std::vector<Eigen::Quaterniond>(100, Eigen::Quaterniond::Identity()), 0.0005, 3);
  EXPECT_FALSE(ScoreJointCentre(still.parent_fit, still.child_fit).ok);

  const Trial few = MakeTrial(StarArc(30.0, 2), 0.0, 4);  // 16 frames
  const ScoreSummary s = ScoreJointCentre(few.parent_true, few.child_true);
  EXPECT_FALSE(s.ok);
  EXPECT_NE(s.message.find("16 frames"), std::string::npos) << s.message;
}

TEST(ScoreJointCentre, JustAboveTheThresholdIsAccepted) {
  ScoreOptions options;
  const Trial t = MakeTrial(StarArc(options.min_second_range_deg / 2 + 1, 20), 0.0, 5);
  EXPECT_TRUE(ScoreJointCentre(t.parent_true, t.child_true, options).ok);
  const Trial below = MakeTrial(StarArc(options.min_second_range_deg / 2 - 1, 20), 0.0, 5);
  EXPECT_FALSE(ScoreJointCentre(below.parent_true, below.child_true, options).ok);
}

// A knee: flexion about the thigh's x axis only, 80 degrees peak to peak. SCoRE alone refuses it
// (RefusesAHingeStillnessAndTooFewFrames); the hinge finds the axis, and the centre is the point of
// it nearest the guess: a guess off the axis sideways comes back onto the true centre, a guess
// moved along the axis stays moved (the motion cannot say where along the axis the centre is).
TEST(ScoreHingeCentre, FindsTheAxisAndTakesThePositionAlongItFromTheGuess) {
  constexpr double kSigma = 0.001;
  const Trial t = MakeTrial(Hinge(40.0, 200), kSigma, 11);
  const double sigma_b = std::hypot(CarriedPointSigma(kPelvis, kHipInPelvis, kSigma),
                                    CarriedPointSigma(kThigh, Eigen::Vector3d::Zero(), kSigma));
  const double bound = 4.0 * sigma_b * HingeCentreGain(t);
  Eigen::Vector3d axis;
  const Eigen::Vector3d sideways(0.0, 0.015, -0.02);  // 25 mm off, across the x axis
  const ScoreSummary s =
      ScoreHingeCentre(t.parent_fit, t.child_fit, kHipInPelvis + sideways, ScoreOptions{}, &axis);
  ASSERT_TRUE(s.ok) << s.message;
  const double error = (s.centre_in_parent - kHipInPelvis).norm();
  const double axis_error_deg = std::acos(std::min(1.0, std::abs(axis.x()))) / kRad;
  std::printf("hinge centre error %.3f mm (bound %.3f mm), axis %.3f deg off; residual %.3f mm\n",
              error * 1e3, bound * 1e3, axis_error_deg, s.residual_rms_mm);
  EXPECT_LT(error, bound);

  const Eigen::Vector3d along(0.03, 0.0, 0.0);
  const ScoreSummary moved = ScoreHingeCentre(t.parent_fit, t.child_fit, kHipInPelvis + along);
  ASSERT_TRUE(moved.ok);
  // The axis's direction error (a few tenths of a degree) tilts the 30 mm slide by under a mm.
  EXPECT_LT((moved.centre_in_parent - kHipInPelvis - along).norm(),
            bound + 0.03 * axis_error_deg * 2.0 * kRad);
}

TEST(ScoreHingeCentre, NoiseFreeHingeIsExactAndTooLittleFlexionIsRefused) {
  const Trial t = MakeTrial(Hinge(40.0, 100), 0.0, 12);
  const ScoreSummary s = ScoreHingeCentre(t.parent_true, t.child_true,
                                          kHipInPelvis + Eigen::Vector3d(0.0, 0.04, 0.01));
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_LT((s.centre_in_parent - kHipInPelvis).norm(), 1e-9);
  EXPECT_LT(s.centre_in_child.norm(), 1e-9);
  EXPECT_NEAR(s.range_deg[0], 80.0, 1e-9);
  EXPECT_LT(s.range_deg[1], 1e-9);  // a hinge: nothing about a second axis, which SCoRE needs

  const Trial small = MakeTrial(Hinge(10.0, 100), 0.0, 13);  // 20 degrees peak to peak
  const ScoreSummary refused = ScoreHingeCentre(small.parent_true, small.child_true, kHipInPelvis);
  EXPECT_FALSE(refused.ok);
  EXPECT_NE(refused.message.find("hinge"), std::string::npos) << refused.message;
}

TEST(PrincipalRotationRanges, ExtentAboutEachPrincipalAxis) {
  std::vector<Eigen::Quaterniond> q;
  for (int i = 0; i <= 40; ++i)
    q.push_back(QuaternionFromAxisAngle(Eigen::Vector3d::UnitZ(), (-15.0 + i) * kRad));
  const std::array<double, 3> r = PrincipalRotationRanges(q);
  EXPECT_NEAR(r[0], 40.0, 1e-9);
  EXPECT_NEAR(r[1], 0.0, 1e-9);
  EXPECT_NEAR(r[2], 0.0, 1e-9);
}

TEST(ScoreOptions, CheckNamesTheBadField) {
  ScoreOptions o;
  EXPECT_EQ(o.Check(), "");
  o.min_frames = 1;
  EXPECT_NE(o.Check().find("min_frames"), std::string::npos);
  o = ScoreOptions{};
  o.min_second_range_deg = -1.0;
  EXPECT_NE(o.Check().find("min_second_range_deg"), std::string::npos);
  o = ScoreOptions{};
  o.min_hinge_range_deg = 180.0;
  EXPECT_NE(o.Check().find("min_hinge_range_deg"), std::string::npos);
}

}  // namespace
}  // namespace hamilton
