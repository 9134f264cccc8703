// `hamilton calibrate-subject --functional` as a library call on generated trials: the synthetic
// humanoid's static T-pose and a functional trial in which each thigh sweeps a star-arc about its
// hip; the calibrated skeleton puts the hips where the humanoid has them, and the summary says
// which centres came from SCoRE.
#include "solve/calibrate_subject.h"

#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/subject_io.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "core/rotation/conversions.h"
#include "synthetic/functional_take.h"
#include "synthetic/humanoid.h"
#include "synthetic/humanoid_measurements.h"
#include "tests/solve/score_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = 3.14159265358979323846;

// The skeleton's markers in every pose, with Gaussian noise of sigma_m per coordinate.
MarkerTrajectories Trial(const Skeleton& skeleton, const std::vector<SkeletonPose>& poses,
                         double sigma_m = 0.0, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  for (const MarkerAttachment& m : skeleton.markers) t.labels.push_back(m.name);
  t.Resize(static_cast<int>(poses.size()));
  for (size_t f = 0; f < poses.size(); ++f) {
    const std::vector<Eigen::Vector3d> p = MarkerPositions(skeleton, poses[f]);
    for (size_t m = 0; m < p.size(); ++m) {
      const Eigen::Vector3d n(noise(rng), noise(rng), noise(rng));
      t.Set(static_cast<int>(f), static_cast<int>(m), p[m] + sigma_m * n, 0.0f);
    }
  }
  return t;
}

// Each hip in turn: eight arcs of 30 degrees (flexion, abduction and between) out and back.
std::vector<SkeletonPose> StarArcs(const Skeleton& skeleton, int frames_per_arc) {
  std::vector<SkeletonPose> out;
  for (const char* thigh : {"thigh_l", "thigh_r"}) {
    const int s = *skeleton.FindSegment(thigh);
    for (int d = 0; d < 8; ++d)
      for (int i = 0; i < frames_per_arc; ++i) {
        SkeletonPose pose = SkeletonPose::Rest(skeleton);
        const Eigen::Vector3d axis(std::cos(d * kPi / 4), 0.0, std::sin(d * kPi / 4));
        const double a = 30.0 * kPi / 180.0 * std::sin(kPi * i / (frames_per_arc - 1));
        pose.rotations[s] = QuaternionFromAxisAngle(axis, a) * pose.rotations[s];
        out.push_back(pose);
      }
  }
  return out;
}

struct Files {
  fs::path dir, static_trial, functional, subject;
  Skeleton truth;
};

Files WriteTrials() {
  HumanoidOptions options;
  options.scale = 1.04;
  const Humanoid humanoid = MakeHumanoid(options);
  Files files;
  files.truth = humanoid.skeleton;
  const fs::path dir = testing::TempDir();
  files.dir = dir;
  files.static_trial = dir / "static.trc";
  files.functional = dir / "hipfunc.trc";
  files.subject = dir / "subject.toml";
  WriteTrc(files.static_trial,
           Trial(files.truth, std::vector<SkeletonPose>(40, SkeletonPose::Rest(files.truth))));
  WriteTrc(files.functional, Trial(files.truth, StarArcs(files.truth, 15)));
  WriteSubjectToml(files.subject, HumanoidMeasurements(humanoid, 0.014));
  return files;
}

// The TRC files hold millimetres to 6 decimals; noise-free trials then give the centre to a
// micrometre (the noise bound is tests/solve/score_joint_centre_test.cpp's).
constexpr double kExactM = 1e-6;

TEST(CalibrateSubject, FunctionalTrialPutsTheHipsAtTheirScoreCentres) {
  const Files files = WriteTrials();
  CalibrateSubjectOptions options;
  options.model = "humanoid";
  options.functional = {files.functional};
  const fs::path out = files.dir / "skeleton.toml";
  const CalibrateSubjectSummary s =
      CalibrateSubject(files.static_trial, files.subject, out, options);
  ASSERT_EQ(s.functional.size(), 4u);  // the hips and the knees (hinges)
  for (const FunctionalCentreSummary& c : s.functional) {
    if (c.hinge) {  // the trial moves the hips only: the knees keep their midpoints
      EXPECT_FALSE(c.functional) << c.point;
      EXPECT_NE(c.not_functional_because.find("too little motion"), std::string::npos);
      continue;
    }
    EXPECT_TRUE(c.functional) << c.point;
    EXPECT_EQ(c.score.frames, 240);
    EXPECT_LT(c.score.residual_rms_mm, 1e-3);
    // The humanoid is built with Harrington's hips (synthetic/humanoid_anatomy.h), the fallback.
    EXPECT_EQ(c.fallback, "harrington");
    EXPECT_LT(c.from_fallback_mm, 1e-3) << c.point;
  }
  const std::string text = s.Format();
  EXPECT_NE(text.find("LHJC   SCoRE (pelvis / thigh_l)"), std::string::npos) << text;
  EXPECT_NE(text.find("LKJC   midpoint, the model's fallback (functional trials: too little"),
            std::string::npos)
      << text;
  const Skeleton calibrated = ReadSkeletonToml(out);
  for (const char* thigh : {"thigh_l", "thigh_r"}) {
    const double error =
        (testing::RestOrigin(calibrated, thigh) - testing::RestOrigin(files.truth, thigh)).norm();
    std::printf("%s: SCoRE hip centre %.6f mm from the truth\n", thigh, error * 1e3);
    EXPECT_LT(error, kExactM) << thigh;
  }
}

// The synthetic functional take of `hamilton synth --functional` (synthetic/functional_take.h):
// star-arcs and a circumduction of each hip, each knee flexed; 1 mm of noise on every marker
// coordinate. The hips come from SCoRE, the knees from their functional axes (the point of the
// axis nearest the markers' midpoint, which is the true centre here), each within 4 sigma of the
// error the noise propagates to it.
TEST(CalibrateSubject, SyntheticFunctionalTakeFindsHipsAndKneesWithinTheNoise) {
  constexpr double kSigma = 0.001;
  const Files files = WriteTrials();
  const std::vector<SkeletonPose> poses = FunctionalPoses(files.truth, {}, 100.0);
  const fs::path trial = files.dir / "functional.trc";
  WriteTrc(trial, Trial(files.truth, poses, kSigma, 5));
  CalibrateSubjectOptions options;
  options.model = "humanoid";
  options.functional = {trial};
  const fs::path out = files.dir / "skeleton.toml";
  const CalibrateSubjectSummary s =
      CalibrateSubject(files.static_trial, files.subject, out, options);
  ASSERT_EQ(s.functional.size(), 4u);
  for (const FunctionalCentreSummary& c : s.functional) EXPECT_TRUE(c.functional) << c.point;
  const Skeleton calibrated = ReadSkeletonToml(out);
  for (const char* child : {"thigh_l", "thigh_r", "shank_l", "shank_r"}) {
    const bool hinge = std::string(child).rfind("shank", 0) == 0;
    const double bound = testing::ScoreBoundM(files.truth, poses, child, kSigma, hinge);
    const double error =
        (testing::RestOrigin(calibrated, child) - testing::RestOrigin(files.truth, child)).norm();
    std::printf("%s: %s centre %.3f mm from the truth (bound %.3f mm)\n", child,
                hinge ? "hinge" : "SCoRE", error * 1e3, bound * 1e3);
    EXPECT_LT(error, bound) << child;
  }
}

TEST(CalibrateSubject, WithoutFunctionalTrialsTheHipsAreHarringtons) {
  const Files files = WriteTrials();
  CalibrateSubjectOptions options;
  options.model = "humanoid";
  const CalibrateSubjectSummary s =
      CalibrateSubject(files.static_trial, files.subject, files.dir / "skeleton.toml", options);
  ASSERT_EQ(s.functional.size(), 4u);
  EXPECT_FALSE(s.functional[0].functional);
  EXPECT_NE(s.Format().find("harrington, the model's fallback"), std::string::npos) << s.Format();
}

TEST(CalibrateSubject, AStaticTrialAsFunctionalIsRefusedNamingIt) {
  const Files files = WriteTrials();
  CalibrateSubjectOptions options;
  options.model = "humanoid";
  options.functional = {files.static_trial};
  const fs::path out = files.dir / "skeleton.toml";
  try {
    CalibrateSubject(files.static_trial, files.subject, out, options);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(files.static_trial.string()), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("too little motion"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace hamilton
