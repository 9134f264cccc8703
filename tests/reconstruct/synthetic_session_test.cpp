// End to end on synthetic sessions: `hamilton synth`'s generator writes a session with exact truth,
// the reconstruction runs on the true rig (calibration is tested on its own) and the evaluation of
// `hamilton evaluate` scores the labelled result against the truth.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/io/c3d.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "reconstruct/reconstruct_session.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

ReconstructionEvaluation ReconstructPreset(const std::string& preset, uint64_t seed,
                                           ReconstructSummary* summary,
                                           double motion_start_s = 0.0) {
  SyntheticSessionOptions options = SyntheticPreset(preset);
  options.seed = seed;
  options.motion_start_s = motion_start_s;
  const fs::path dir = testing::TempDir() / preset;
  WriteSyntheticSession(GenerateSyntheticSession(options), dir);
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  // Labelling against the true skeleton: this tests reconstruction, not subject calibration
  // (tests/e2e/pipeline_test.cpp calibrates the subject as `hamilton run` does).
  fs::copy_file(dir / "truth" / "skeleton.toml", dir / "skeleton.toml");
  *summary = ReconstructSession(dir);
  const SessionEvaluation evaluation = EvaluateSessionDir(dir);
  EXPECT_TRUE(evaluation.reconstruction.has_value());
  // Both files hold the same trajectories.
  const MarkerTrajectories c3d = ReadC3dTrajectories(dir / "results" / "markers.c3d");
  const MarkerTrajectories trc = ReadTrc(dir / "results" / "markers.trc");
  EXPECT_EQ(c3d.labels, trc.labels);
  EXPECT_EQ(c3d.num_frames, trc.num_frames);
  return evaluation.reconstruction.value_or(ReconstructionEvaluation{});
}

// The bars every preset meets: sub-millimetre RMSE, 98 % coverage, 99.5 % labels right, no swaps;
// printed under `preset`.
void ExpectTheBars(const char* preset, const ReconstructionEvaluation& e,
                   const ReconstructSummary& summary) {
  SCOPED_TRACE(preset);
  EXPECT_LT(e.marker_rmse_mm, 1.0);
  EXPECT_GE(e.coverage, 0.98);
  EXPECT_GE(e.label_accuracy, 0.995);
  EXPECT_EQ(e.swaps, 0);
  std::printf("%s: RMSE %.3f mm, coverage %.4f, label accuracy %.5f, swaps %d, %.0f fps\n", preset,
              e.marker_rmse_mm, e.coverage, e.label_accuracy, e.swaps, summary.frames_per_second);
}

TEST(SyntheticSession, TinyPresetLabelled) {
  ReconstructSummary summary;
  const ReconstructionEvaluation e = ReconstructPreset("tiny", 3, &summary);
  EXPECT_TRUE(summary.labelled);
  EXPECT_EQ(summary.labelling.tpose_frame, 0);
  EXPECT_TRUE(e.matched_by_name);
  ExpectTheBars("tiny", e, summary);
}

// A session of rig.toml, session.toml without [board] and capture/ alone reconstructs (the board
// describes a calibration take, which this session does not have).
TEST(SyntheticSession, ReconstructsWithoutBoardOrCalibrationTake) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.seed = 4;
  const fs::path dir = testing::TempDir() / "no_board";
  SyntheticSession session = GenerateSyntheticSession(options);
  session.config.board.reset();
  WriteSyntheticSession(session, dir);
  fs::remove_all(dir / "calibration");
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  // Labelling against the true skeleton: this tests reconstruction, not subject calibration
  // (tests/e2e/pipeline_test.cpp calibrates the subject as `hamilton run` does).
  fs::copy_file(dir / "truth" / "skeleton.toml", dir / "skeleton.toml");
  ASSERT_FALSE(ReadSessionToml(dir / "session.toml").board.has_value());
  const ReconstructSummary summary = ReconstructSession(dir);
  EXPECT_TRUE(summary.labelled);
  EXPECT_TRUE(fs::exists(dir / "results" / "markers.c3d"));
}

TEST(SyntheticSession, SmallPresetMeetsTheBars) {
  ReconstructSummary summary;
  const ReconstructionEvaluation e = ReconstructPreset("small", 7, &summary);
  ExpectTheBars("small", e, summary);
}

// No T-pose: the take starts mid-stride (1 s into the motion) and the first labels come from the
// skeleton's segments and joints in any pose (labelling_any_pose.h).
TEST(SyntheticSession, TinyPresetStartedMidStride) {
  ReconstructSummary summary;
  const ReconstructionEvaluation e = ReconstructPreset("tiny", 5, &summary, 1.0);
  EXPECT_TRUE(summary.labelling.any_pose);
  EXPECT_TRUE(e.matched_by_name);
  ExpectTheBars("tiny mid-stride", e, summary);
  EXPECT_GE(e.label_accuracy, 0.999);
}

}  // namespace
}  // namespace hamilton
