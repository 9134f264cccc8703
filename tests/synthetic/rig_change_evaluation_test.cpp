// The figures of results/rig_changes.toml against truth/bumps.toml come out as constructed.
#include <cmath>

#include <gtest/gtest.h>

#include "core/rotation/conversions.h"
#include "synthetic/camera_bumps.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/rig_generator.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

TEST(EvaluateRigChanges, ConstructedErrors) {
  const Rig truth_rig = GenerateSyntheticRig({}, 5);
  const std::vector<RigChange> truth = TrueRigChanges(truth_rig, {{3, 240, 0.1}});
  // The calibrated rig is off by 0.02 deg for camera 3 (its calibration error), and the change
  // found reproduces the true turn on that pose, 6 frames late: the turn error is 0, the absolute
  // error the calibration's.
  Rig estimated = truth_rig;
  Rigid3d& before = estimated.cameras[3].cam_from_world;
  const Eigen::Quaterniond error = QuaternionFromAxisAngle(Eigen::Vector3d::UnitY(), 0.02 * kDeg);
  before = Rigid3d(error, Eigen::Vector3d::Zero()) * before;
  RigChange found = truth[0];
  found.from_frame = 246;
  found.cam_from_world = BumpedPose(before, 0.1);
  RigChange spurious = found;
  spurious.camera = truth_rig.cameras[5].name;
  const RigChangeEvaluation e =
      EvaluateRigChanges({found, spurious}, truth, estimated, truth_rig, 240.0);
  EXPECT_EQ(e.true_changes, 1);
  EXPECT_EQ(e.found_changes, 2);
  EXPECT_EQ(e.matched, 1);
  EXPECT_EQ(e.missed, 0);
  EXPECT_EQ(e.false_changes, 1);
  EXPECT_EQ(e.frame_error_max, 6);
  EXPECT_DOUBLE_EQ(e.frame_error_max_s, 0.025);
  EXPECT_NEAR(e.turn_error_deg_max, 0.0, 1e-9);
  EXPECT_NEAR(e.rotation_error_deg_max, 0.02, 1e-9);
  EXPECT_NEAR(e.position_error_mm_max, 0.0, 1e-9);

  // A turn found 0.005 deg short: the turn error is 0.005 deg.
  found.cam_from_world = BumpedPose(before, 0.095);
  EXPECT_NEAR(EvaluateRigChanges({found}, truth, estimated, truth_rig, 240.0).turn_error_deg_max,
              0.005, 1e-9);
  // Nothing found: a miss.
  const RigChangeEvaluation none = EvaluateRigChanges({}, truth, estimated, truth_rig, 240.0);
  EXPECT_EQ(none.missed, 1);
  EXPECT_EQ(none.matched, 0);
}

// The focal length after a change: its `matrix`, else the rig's; against the truth's (absolute)
// and as a change against the one before it.
TEST(EvaluateRigChanges, FocalErrors) {
  const Rig truth_rig = GenerateSyntheticRig({}, 5);
  const std::vector<RigChange> truth = TrueRigChanges(truth_rig, {{3, 240, 0.1, 0.5}});
  ASSERT_TRUE(truth[0].lens.has_value());
  // The calibrated focal length 0.1 % long; the change found scales it by 1.004 (0.1 % short of
  // the true 1.005).
  Rig estimated = truth_rig;
  estimated.cameras[3].intrinsics[kFx] *= 1.001;
  estimated.cameras[3].intrinsics[kFy] *= 1.001;
  RigChange found = truth[0];
  found.lens->intrinsics[kFx] = estimated.cameras[3].fx() * 1.004;
  found.lens->intrinsics[kFy] = estimated.cameras[3].fy() * 1.004;
  const RigChangeEvaluation e = EvaluateRigChanges({found}, truth, estimated, truth_rig, 240.0);
  EXPECT_NEAR(e.focal_error_percent_max, 100.0 * std::abs(1.001 * 1.004 / 1.005 - 1.0), 1e-9);
  EXPECT_NEAR(e.focal_change_error_percent_max, 100.0 * std::abs(1.004 / 1.005 - 1.0), 1e-9);
  // Found without intrinsics: the rig's focal length is taken (the change missed entirely).
  found.lens.reset();
  const RigChangeEvaluation kept = EvaluateRigChanges({found}, truth, estimated, truth_rig, 240.0);
  EXPECT_NEAR(kept.focal_change_error_percent_max, 100.0 * std::abs(1.0 / 1.005 - 1.0), 1e-9);
}

TEST(EvaluateRigChanges, JsonUnderReconstruction) {
  SessionEvaluation e;
  e.reconstruction = ReconstructionEvaluation{};
  EXPECT_NE(EvaluationToJson(e).find("\"rig_changes\": null"), std::string::npos);
  e.rig_changes = RigChangeEvaluation{};
  e.rig_changes->true_changes = 1;
  e.rig_changes->missed = 1;
  const std::string json = EvaluationToJson(e);
  for (const char* key : {"\"rig_changes\": {\"true\": 1", "\"missed\": 1", "\"false\": 0",
                          "\"turn_error_deg_max\": null", "\"frame_error_max\": null"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
}

}  // namespace
}  // namespace hamilton
