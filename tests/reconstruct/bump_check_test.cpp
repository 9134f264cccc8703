// The bumped-camera check end to end: `hamilton synth`'s generator knocks cameras during the
// capture of the tiny preset (6 cameras, 120 Hz, 1 s), the reconstruction runs on the true rig
// (calibration is tested on its own) and `hamilton evaluate`'s figures score the changes found
// against truth/bumps.toml.
#include "reconstruct/bump_check.h"

#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "core/io/rig_changes_toml.h"
#include "core/io/text_io.h"
#include "core/rotation/conversions.h"
#include "reconstruct/reconstruct_session.h"
#include "synthetic/camera_bumps.h"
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
  BumpCheckOptions bad_intrinsics;
  bad_intrinsics.intrinsics.principal_point_chi2 = std::nan("");
  EXPECT_NE(bad_intrinsics.Check(), "");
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

// |solved - true| of fx, fy, cx, cy of a re-solved change against the true camera after the
// knock, in units of the re-solve's standard errors (a parameter kept, standard error 0: 0 when
// it is the true value, else infinite) (sigma^2 (J^T J)^-1 with sigma from its
// residuals: the injected centroid noise and the other cameras' triangulation noise; the unit test
// tests/reconstruct/intrinsics_resection_test.cpp checks them against an independent derivation).
Eigen::Vector4d IntrinsicErrorsInSd(const CameraChange& change, const Camera& truth) {
  Eigen::Vector4d out;
  for (int i = 0; i < 4; ++i) {
    const double error = std::abs(change.lens->intrinsics[i] - truth.intrinsics[i]);
    const double sd = change.intrinsics.standard_error[i];
    out[i] = sd > 0.0 ? error / sd : error == 0.0 ? 0.0 : INFINITY;
  }
  return out;
}

Camera TrueCameraAfter(const Outcome& out, const std::vector<CameraBump>& bumps, int camera,
                       int frame) {
  return CameraAtFrame(ReadRigToml(out.dir / "truth" / "rig.toml"), bumps, camera, frame);
}

// A lens knocked with the camera (0.5 deg and +0.5 % focal length: ~10 px, beyond the 8 px search
// radius, found by its matches vanishing and the wide search), repaired with
// resolve_intrinsics (--bump-intrinsics): the step within 0.1 s, the pose within 0.01 deg, the
// focal length within 4 standard errors of the re-solve, the markers within 1.02 x the RMSE of the
// capture without the bump; the change in rig_changes.toml carries the intrinsics. Without the
// option the pose is repaired alone and the markers pay for the focal length left wrong.
TEST(BumpCheck, AKnockedLensIsRepairedWithItsIntrinsics) {
  const std::vector<CameraBump> bumps = {{2, 60, 0.5, 0.5}};
  ReconstructOptions with;
  with.bump_check.resolve_intrinsics = true;
  // TempDir() empties the test's folder: the session read last is made last.
  const Outcome plain = ReconstructTiny(5, {}, "lens_plain");
  const Outcome pose_only = ReconstructTiny(5, bumps, "lens_pose_only");
  const Outcome repaired = ReconstructTiny(5, bumps, "lens_repaired", with);
  ASSERT_EQ(repaired.summary.bump_check.changes.size(), 1u);
  const CameraChange& change = repaired.summary.bump_check.changes[0];
  EXPECT_EQ(change.camera, 2);
  EXPECT_TRUE(change.lost_views);  // beyond the search radius: no residual step to see
  ExpectFoundAndRepaired(repaired, 1);
  ASSERT_TRUE(change.lens.has_value());
  const Camera truth = TrueCameraAfter(repaired, bumps, 2, 60);
  const Eigen::Vector4d errors = IntrinsicErrorsInSd(change, truth);
  EXPECT_LT(errors.maxCoeff(), 4.0) << errors.transpose();
  const RigChangeEvaluation& e = repaired.evaluation.rig_changes.value();
  EXPECT_LT(e.focal_error_percent_max,
            400.0 * change.intrinsics.standard_error[0] / truth.fx() + 1e-9);
  const std::vector<RigChange> file =
      ReadRigChangesToml(repaired.dir / "results" / "rig_changes.toml");
  ASSERT_EQ(file.size(), 1u);
  ASSERT_TRUE(file[0].lens.has_value());
  EXPECT_EQ(file[0].lens->intrinsics, change.lens->intrinsics);

  ASSERT_TRUE(plain.evaluation.reconstruction && repaired.evaluation.reconstruction &&
              pose_only.evaluation.reconstruction);
  const double rmse_plain = plain.evaluation.reconstruction->marker_rmse_mm;
  const double rmse_repaired = repaired.evaluation.reconstruction->marker_rmse_mm;
  const double rmse_pose_only = pose_only.evaluation.reconstruction->marker_rmse_mm;
  EXPECT_LE(rmse_repaired, 1.02 * rmse_plain);
  ASSERT_EQ(pose_only.summary.bump_check.changes.size(), 1u);
  EXPECT_FALSE(pose_only.summary.bump_check.changes[0].lens.has_value());
  // The pose alone mimics the focal change by moving the centre along the optical axis (a dolly
  // looks like a zoom on a volume far from the camera): its images fit nearly as well, its centre
  // is off, its turn no better.
  const CameraChange& alone = pose_only.summary.bump_check.changes[0];
  const RigChangeEvaluation& e_alone = pose_only.evaluation.rig_changes.value();
  EXPECT_GT(e_alone.position_error_mm_max, e.position_error_mm_max);
  EXPECT_GE(alone.rms_px, change.rms_px);
  std::printf(
      "pose only: centre moved %.2f mm (error %.2f mm), turn error %.5f deg, re-solve RMS %.4f px "
      "(%.4f px with the intrinsics, centre error %.2f mm)\n",
      alone.shift_mm, e_alone.position_error_mm_max, e_alone.turn_error_deg_max, alone.rms_px,
      change.rms_px, e.position_error_mm_max);
  std::printf(
      "0.5 deg + 0.5 %% focal: found at frame %d (true 60), turn error %.5f deg, focal error "
      "%.4f %% (fx %.2f sd %.2f, fy %.2f sd %.2f, true %.2f; errors in sd %.2f %.2f %.2f %.2f), "
      "RMSE %.4f mm with the intrinsics, %.4f mm pose only, %.4f mm without the bump\n",
      change.from_frame, e.turn_error_deg_max, e.focal_error_percent_max,
      change.lens->intrinsics[kFx], change.intrinsics.standard_error[0],
      change.lens->intrinsics[kFy], change.intrinsics.standard_error[1], truth.fx(), errors[0],
      errors[1], errors[2], errors[3], rmse_repaired, rmse_pose_only, rmse_plain);
}

// resolve_intrinsics on a pure turn: the intrinsics re-solved stay within 4 standard errors of
// the true (unchanged) ones, and the pose is repaired as without the option.
TEST(BumpCheck, ResolvedIntrinsicsOfAPureTurnStayWithinTheirNoise) {
  const std::vector<CameraBump> bumps = {{2, 60, 0.1}};
  ReconstructOptions with;
  with.bump_check.resolve_intrinsics = true;
  const Outcome out = ReconstructTiny(5, bumps, "lens_pure_turn", with);
  ASSERT_EQ(out.summary.bump_check.changes.size(), 1u);
  const CameraChange& change = out.summary.bump_check.changes[0];
  ExpectFoundAndRepaired(out, 1);
  ASSERT_TRUE(change.lens.has_value());
  const Camera truth = TrueCameraAfter(out, bumps, 2, 60);
  const Eigen::Vector4d errors = IntrinsicErrorsInSd(change, truth);
  EXPECT_LT(errors.maxCoeff(), 4.0) << errors.transpose();
  std::printf("pure 0.1 deg turn: focal %+.4f %% (sd %.4f %%), errors in sd %.2f %.2f %.2f %.2f\n",
              change.focal_change_percent, 100.0 * change.intrinsics.standard_error[0] / truth.fx(),
              errors[0], errors[1], errors[2], errors[3]);
}

}  // namespace
}  // namespace hamilton
