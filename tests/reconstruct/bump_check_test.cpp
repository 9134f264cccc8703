// The bumped-camera check end to end: `hamilton synth`'s generator knocks cameras during the
// capture of the tiny preset (6 cameras, 120 Hz, 1 s), the reconstruction runs on the true rig
// (calibration is tested on its own) and `hamilton evaluate`'s figures score the changes found
// against truth/bumps.toml.
#include "reconstruct/bump_check.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "core/io/rig_changes_toml.h"
#include "core/rotation/conversions.h"
#include "reconstruct/reconstruct_session.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

struct Outcome {
  ReconstructSummary summary;
  SessionEvaluation evaluation;
  fs::path dir;
};

Outcome ReconstructTiny(uint64_t seed, const std::vector<CameraBump>& bumps,
                        const std::string& name, const ReconstructOptions& options = {}) {
  SyntheticSessionOptions synth = SyntheticPreset("tiny");
  synth.seed = seed;
  synth.capture.bumps = bumps;
  Outcome out;
  out.dir = testing::TempDir() / name;
  WriteSyntheticSession(GenerateSyntheticSession(synth), out.dir);
  fs::copy_file(out.dir / "truth" / "rig.toml", out.dir / "rig.toml");
  out.summary = ReconstructSession(out.dir, options);
  out.evaluation = EvaluateSessionDir(out.dir);
  return out;
}

// Every true change found (and no other) within 0.1 s, its pose within 0.01 deg of the truth
// (absolute: the rig is the true one here, so no calibration error stands between them).
void ExpectFoundAndRepaired(const Outcome& out, int changes) {
  ASSERT_TRUE(out.evaluation.rig_changes.has_value());
  const RigChangeEvaluation& e = *out.evaluation.rig_changes;
  EXPECT_EQ(e.true_changes, changes);
  EXPECT_EQ(e.matched, changes);
  EXPECT_EQ(e.false_changes, 0);
  EXPECT_LE(e.frame_error_max_s, 0.1);
  EXPECT_LE(e.rotation_error_deg_max, 0.01);
  EXPECT_LE(e.turn_error_deg_max, 0.01);
}

// The bars for one camera turned 0.1 deg at a known frame: the step found within 0.1 s,
// the repaired pose within 0.01 deg of the truth, no change for the other cameras, the markers
// within 1.02 x the RMSE of the same capture without the bump. The tolerances are the issue's;
// what the noise allows is far tighter: 0.2 px centroid noise over ~1500 markers seen by the
// camera after the bump puts the re-solved rotation within ~0.001 deg, and the step of ~2 px
// against a median-residual noise floor of ~0.05 px is placed to the frame.
TEST(BumpCheck, OneBumpedCameraIsFoundAndRepaired) {
  const Outcome plain = ReconstructTiny(5, {}, "plain");
  const Outcome bumped = ReconstructTiny(5, {{2, 60, 0.1}}, "bumped");
  // rig.toml is a copy of truth/rig.toml: it must still be.
  const std::string rig_before = ReadFileToString(bumped.dir / "truth" / "rig.toml");

  ASSERT_TRUE(bumped.summary.bump_check.ran);
  ASSERT_EQ(bumped.summary.bump_check.changes.size(), 1u);
  const CameraChange& change = bumped.summary.bump_check.changes[0];
  EXPECT_EQ(change.camera, 2);
  EXPECT_NEAR(change.turn_deg, 0.1, 0.01);
  ExpectFoundAndRepaired(bumped, 1);

  ASSERT_TRUE(plain.evaluation.reconstruction && bumped.evaluation.reconstruction);
  const double rmse_plain = plain.evaluation.reconstruction->marker_rmse_mm;
  const double rmse_bumped = bumped.evaluation.reconstruction->marker_rmse_mm;
  EXPECT_LE(rmse_bumped, 1.02 * rmse_plain);
  std::printf(
      "bump found at frame %d (true 60), turn %.5f deg, pose error %.5f deg, "
      "RMSE %.4f mm vs %.4f mm without the bump, check %.3f s\n",
      change.from_frame, change.turn_deg,
      bumped.evaluation.rig_changes.value_or(RigChangeEvaluation{}).rotation_error_deg_max,
      rmse_bumped, rmse_plain, bumped.summary.bump_check.seconds);

  // results/rig_changes.toml says the same, and rig.toml is untouched.
  const std::vector<RigChange> file =
      ReadRigChangesToml(bumped.dir / "results" / "rig_changes.toml");
  ASSERT_EQ(file.size(), 1u);
  EXPECT_EQ(file[0].camera, "cam_03");
  EXPECT_EQ(file[0].from_frame, change.from_frame);
  EXPECT_LT(AngularDistance(file[0].cam_from_world.rotation, change.cam_from_world.rotation),
            1e-12);
  EXPECT_EQ(ReadFileToString(bumped.dir / "rig.toml"), rig_before);
}

// No bump, no change, over several seeds: the false-positive check.
TEST(BumpCheck, NoChangeWithoutABump) {
  for (uint64_t seed : {1, 2, 3, 4}) {
    const Outcome plain = ReconstructTiny(seed, {}, "seed" + std::to_string(seed));
    ASSERT_TRUE(plain.summary.bump_check.ran);
    EXPECT_TRUE(plain.summary.bump_check.changes.empty()) << "seed " << seed;
    EXPECT_TRUE(ReadRigChangesToml(plain.dir / "results" / "rig_changes.toml").empty());
    ASSERT_TRUE(plain.evaluation.rig_changes.has_value());
    EXPECT_EQ(plain.evaluation.rig_changes->false_changes, 0);
  }
}

// Two cameras, one of them knocked twice (back part of the way the second time).
TEST(BumpCheck, SeveralStepsAndCameras) {
  const Outcome out = ReconstructTiny(6, {{1, 36, 0.1}, {1, 84, -0.15}, {4, 60, 0.08}}, "several");
  ExpectFoundAndRepaired(out, 3);
}

// A knock far beyond the search radius (1.5 deg: ~30 px against 8 px) cannot be matched by the
// leave-one-out search: without the wide search no pose is made up for it (the camera's views are
// simply lost, as with the check off), and a step the check saw is listed as unrepaired, naming
// the camera.
TEST(BumpCheck, AMoveBeyondTheSearchRadiusIsNotMadeUpWithoutTheWideSearch) {
  ReconstructOptions off;
  off.bump_check.enabled = false;
  ReconstructOptions narrow;
  narrow.bump_check.wide_search.enabled = false;
  const Outcome ignored = ReconstructTiny(5, {{2, 60, 1.5}}, "ignored", off);
  const Outcome checked = ReconstructTiny(5, {{2, 60, 1.5}}, "checked", narrow);
  EXPECT_TRUE(checked.summary.bump_check.changes.empty());
  for (const CameraChange& step : checked.summary.bump_check.unrepaired) EXPECT_EQ(step.camera, 2);
  std::printf("1.5 deg: %zu unrepaired steps listed\n",
              checked.summary.bump_check.unrepaired.size());
  ASSERT_TRUE(ignored.evaluation.reconstruction && checked.evaluation.reconstruction);
  EXPECT_LE(checked.evaluation.reconstruction->marker_rmse_mm,
            1.001 * ignored.evaluation.reconstruction->marker_rmse_mm);
}

// The wide search (reconstruct/bump_search.h) repairs the same knock: found, its pose within the
// bars of the 0.1 deg knock, and the markers as good as without the bump.
TEST(BumpCheck, AKnockBeyondTheSearchRadiusIsRepairedByTheWideSearch) {
  const Outcome plain = ReconstructTiny(5, {}, "plain_wide");
  const Outcome bumped = ReconstructTiny(5, {{2, 60, 1.5}}, "wide");
  ASSERT_EQ(bumped.summary.bump_check.changes.size(), 1u);
  const CameraChange& change = bumped.summary.bump_check.changes[0];
  EXPECT_EQ(change.camera, 2);
  ExpectFoundAndRepaired(bumped, 1);
  ASSERT_TRUE(plain.evaluation.reconstruction && bumped.evaluation.reconstruction);
  const double rmse_plain = plain.evaluation.reconstruction->marker_rmse_mm;
  const double rmse_bumped = bumped.evaluation.reconstruction->marker_rmse_mm;
  std::printf(
      "1.5 deg: found at frame %d (true 60), turn %.5f deg, %zu unrepaired steps, RMSE "
      "%.4f mm vs %.4f mm without the bump\n",
      change.from_frame, change.turn_deg, bumped.summary.bump_check.unrepaired.size(), rmse_bumped,
      rmse_plain);
  EXPECT_LE(rmse_bumped, 1.02 * rmse_plain);
}

TEST(BumpCheck, OffMeansNoFileAndNoCheck) {
  ReconstructOptions options;
  options.bump_check.enabled = false;
  const Outcome out = ReconstructTiny(5, {{2, 60, 0.1}}, "off", options);
  EXPECT_FALSE(out.summary.bump_check.ran);
  EXPECT_FALSE(fs::exists(out.dir / "results" / "rig_changes.toml"));
  EXPECT_FALSE(out.evaluation.rig_changes.has_value());
  BumpCheckOptions bad;
  bad.frame_stride = 0;
  EXPECT_NE(bad.Check(), "");
}

// A 2 deg knock (tiny seed 5: beyond the search radius, repaired by the wide search): the round's
// residual series, measured through the old pose, matched wrong centroids after the knock and
// shows a spurious step beside the real one. Listed at once it is an unrepaired warning
// (defer_beside_repair false); left to the next round, which measures the camera again through
// the repaired pose, it is not found again: one change and no warning.
TEST(BumpCheck, SpuriousStepsBesideARepairedKnockAreNotListed) {
  ReconstructOptions at_once;
  at_once.bump_check.defer_beside_repair = false;
  const Outcome listed = ReconstructTiny(5, {{2, 60, 2.0}}, "spurious_listed", at_once);
  EXPECT_EQ(listed.summary.bump_check.changes.size(), 1u);
  EXPECT_GE(listed.summary.bump_check.unrepaired.size(), 1u);  // the cause is present
  const Outcome deferred = ReconstructTiny(5, {{2, 60, 2.0}}, "spurious_deferred");
  ASSERT_EQ(deferred.summary.bump_check.changes.size(), 1u);
  EXPECT_EQ(deferred.summary.bump_check.changes[0].camera, 2);
  EXPECT_TRUE(deferred.summary.bump_check.unrepaired.empty());
  ExpectFoundAndRepaired(deferred, 1);
  std::printf("2 deg: %zu unrepaired steps listed at once, %zu with them left to the next round\n",
              listed.summary.bump_check.unrepaired.size(),
              deferred.summary.bump_check.unrepaired.size());
}

}  // namespace
}  // namespace hamilton
