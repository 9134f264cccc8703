// A session with a functional take (`hamilton synth --functional`): the subject step of
// `hamilton run` reconstructs the take of centroids, labels it against the skeleton calibrated
// from the static take alone, and puts the hips (SCoRE) and knees (functional axes) where the
// synthetic body has them, within the error the reconstruction noise propagates to them.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "app/session_subject.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/synthetic_session.h"
#include "tests/solve/score_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// RMS per coordinate of the reconstructed functional trial against the true marker positions,
// metres (the samples it holds).
double FunctionalNoiseM(const SyntheticSession& session, const MarkerTrajectories& trial) {
  const Skeleton& skeleton = session.humanoid.skeleton;
  double sum = 0.0;
  long n = 0;
  for (int f = 0; f < trial.num_frames; ++f) {
    const std::vector<Eigen::Vector3d> truth =
        MarkerPositions(skeleton, session.functional_poses[f]);
    for (int m = 0; m < trial.num_markers(); ++m) {
      const std::optional<int> k = skeleton.FindMarker(trial.labels[m]);
      if (!k || !trial.Valid(f, m)) continue;
      sum += (trial.At(f, m) - truth[*k]).squaredNorm();
      ++n;
    }
  }
  return std::sqrt(sum / (3.0 * n));
}

TEST(FunctionalSession, TheTakeIsLabelledAndPutsHipsAndKneesWithinTheNoise) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.functional_take.enabled = true;
  // At tiny's 120 Hz the swinging foot moves up to 3 cm a frame and the tracker loses it; the
  // protocol is a fast one, and a lab records it at the capture's usual 240 Hz.
  options.rate_hz = 240.0;
  const SyntheticSession session = GenerateSyntheticSession(options);
  const fs::path dir = testing::TempDir() / "session";
  WriteSyntheticSession(session, dir);
  WriteRigToml(SessionPaths(dir).rig_toml(), session.rig);  // the calibration is not under test

  const SessionSubjectSummary s = CalibrateSessionSubject(dir);
  ASSERT_EQ(s.functional_takes.size(), 1u);
  const SessionFunctionalTake& take = s.functional_takes[0];
  EXPECT_EQ(take.frames, static_cast<int>(session.functional_poses.size()));
  EXPECT_EQ(take.labelled_markers, static_cast<int>(session.humanoid.skeleton.markers.size()));
  EXPECT_GT(take.coverage, 0.95);
  EXPECT_TRUE(fs::exists(dir / "results" / "static_skeleton.toml"));
  ASSERT_EQ(s.calibration.functional.size(), 4u);
  for (const FunctionalCentreSummary& c : s.calibration.functional)
    EXPECT_TRUE(c.functional) << c.point << ": " << c.not_functional_because;

  // The bound: SCoRE's propagated error for the measured noise (score_testing.h), plus the
  // static take's: the centre is found relative to the static means, which carry sigma / sqrt(n)
  // (n static frames; times 4 for a 4-sigma bound, sqrt(2): the centre and the markers' mean).
  const double sigma = FunctionalNoiseM(session, ReadTrc(take.trial));
  const double static_m =
      4.0 * std::sqrt(2.0) * sigma / std::sqrt(s.calibration.calibration.frames_used);
  const SkeletonEvaluation e =
      EvaluateSkeleton(ReadSkeletonToml(s.skeleton_path), session.humanoid.skeleton);
  const char* children[2][2] = {{"thigh_l", "thigh_r"}, {"shank_l", "shank_r"}};
  for (int joint = 0; joint < 2; ++joint)
    for (int side = 0; side < 2; ++side) {
      const double bound_mm =
          1e3 * (testing::ScoreBoundM(session.humanoid.skeleton, session.functional_poses,
                                      children[joint][side], sigma, joint == 1) +
                 static_m);
      const double error_mm =
          joint == 0 ? e.hip_centre_error_mm[side] : e.knee_centre_error_mm[side];
      std::printf("%s centre %.3f mm from the truth (bound %.3f mm; noise %.3f mm)\n",
                  children[joint][side], error_mm, bound_mm, sigma * 1e3);
      EXPECT_LT(error_mm, bound_mm) << children[joint][side];
    }
}

}  // namespace
}  // namespace hamilton
