// CalibrateRig on synthetic scenes built from core types (rig_fixture.h): exact recovery without
// noise, the statistics of the residuals with noise, and the world frame set by the floor board
// with no alignment to the truth.

#include "calib/calibrate_rig.h"

#include <cmath>

#include <gtest/gtest.h>

#include "calib/pose_averaging.h"
#include "core/rotation/conversions.h"
#include "tests/calib/rig_fixture.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::MakeRigScene;
using testing::RigScene;
using testing::RigSceneOptions;

struct RigErrors {
  double max_center_m = 0.0;
  double max_rotation_rad = 0.0;
  double max_focal_rel = 0.0;
  double max_principal_px = 0.0;
};

RigErrors CompareRigs(const std::vector<Camera>& truth, const Rig& rig) {
  RigErrors errors;
  EXPECT_EQ(rig.cameras.size(), truth.size());
  for (size_t c = 0; c < truth.size() && c < rig.cameras.size(); ++c) {
    const Camera& t = truth[c];
    const Camera& e = rig.cameras[c];
    EXPECT_EQ(e.name, t.name);
    errors.max_center_m =
        std::max(errors.max_center_m, (e.CenterInWorld() - t.CenterInWorld()).norm());
    errors.max_rotation_rad =
        std::max(errors.max_rotation_rad,
                 AngularDistance(e.cam_from_world.rotation, t.cam_from_world.rotation));
    errors.max_focal_rel = std::max(
        {errors.max_focal_rel, std::abs(e.fx() / t.fx() - 1.0), std::abs(e.fy() / t.fy() - 1.0)});
    errors.max_principal_px =
        std::max({errors.max_principal_px, std::abs(e.cx() - t.cx()), std::abs(e.cy() - t.cy())});
  }
  return errors;
}

TEST(CalibrateRig, RecoversTheTruthWithoutNoiseInTheFloorsWorldFrame) {
  const RigScene scene = MakeRigScene(RigSceneOptions{.noise_px = 0.0});
  RigCalibrationSummary summary;
  const Rig rig = CalibrateRig(scene.board, scene.inputs, RigCalibrationOptions(), &summary);
  EXPECT_TRUE(summary.floor_used);
  EXPECT_TRUE(rig.adjusted);
  EXPECT_LT(summary.rms_px, 1e-6);
  EXPECT_DOUBLE_EQ(rig.error_px, summary.rms_px);
  // No alignment: the floor board alone puts the rig in the world frame.
  const RigErrors errors = CompareRigs(scene.truth, rig);
  EXPECT_LT(errors.max_center_m, 1e-6);
  EXPECT_LT(errors.max_rotation_rad, 1e-6);
  EXPECT_LT(errors.max_focal_rel, 1e-6);
  EXPECT_LT(errors.max_principal_px, 1e-4);
  for (size_t c = 0; c < scene.truth.size(); ++c)
    for (int k = kK1; k <= kK3; ++k)
      EXPECT_NEAR(rig.cameras[c].intrinsics[k], scene.truth[c].intrinsics[k], 1e-6) << "k " << k;
  for (const CameraCalibrationSummary& camera : summary.cameras) {
    EXPECT_GT(camera.num_views, 10) << camera.name;
    EXPECT_EQ(camera.num_outliers, 0) << camera.name;
  }
}

// With Gaussian pixel noise sigma, the least-squares residual sum over 2N residuals with p fitted
// parameters is sigma^2 * chi^2(2N - p): E[RMS^2] = sigma^2 (2N - p) / (2N), and the RMS has a
// relative standard deviation of about 1 / sqrt(2 (2N - p)).
TEST(CalibrateRig, ResidualsMatchTheInjectedNoise) {
  const double sigma = 0.5;
  const RigScene scene =
      MakeRigScene(RigSceneOptions{.num_frames = 100, .noise_px = sigma, .seed = 11});
  RigCalibrationSummary summary;
  const Rig rig = CalibrateRig(scene.board, scene.inputs, RigCalibrationOptions(), &summary);
  const double two_n = 2.0 * summary.num_observations;
  const double dof = two_n - summary.num_free_parameters;
  ASSERT_GT(dof, 1000.0);
  const double expected_rms = sigma * std::sqrt(dof / two_n);
  const double relative_sd = 1.0 / std::sqrt(2.0 * dof);
  EXPECT_NEAR(summary.rms_px / expected_rms, 1.0, 4.0 * relative_sd)
      << "rms " << summary.rms_px << " expected " << expected_rms;
  EXPECT_NEAR(summary.sigma_estimate_px / sigma, 1.0, 4.0 * relative_sd);
  int outliers = 0;
  for (const CameraCalibrationSummary& camera : summary.cameras) outliers += camera.num_outliers;
  EXPECT_LE(outliers, 2);  // 5 sigma: P = exp(-12.5) = 4e-6 per corner

  // Accuracy scales with sigma. On this 4-camera ring with ~40 views per camera, 0.5 px gave
  // 5.2 mm, 0.29 deg (principal point off by up to 6 px) and 0.14 % at worst, and 0.2 px gave 0.4
  // of that: the tolerances are twice the measured figures.
  const RigErrors errors = CompareRigs(scene.truth, rig);
  EXPECT_LT(errors.max_center_m, 0.02 * sigma);
  EXPECT_LT(errors.max_rotation_rad, 0.02 * sigma);
  EXPECT_LT(errors.max_focal_rel, 0.006 * sigma);
}

TEST(CalibrateRig, WithoutFloorTheFirstCameraIsTheWorld) {
  const RigScene scene = MakeRigScene(RigSceneOptions{.noise_px = 0.0, .floor = false});
  RigCalibrationSummary summary;
  const Rig rig = CalibrateRig(scene.board, scene.inputs, RigCalibrationOptions(), &summary);
  EXPECT_FALSE(summary.floor_used);
  EXPECT_LT(AngularDistance(rig.cameras[0].cam_from_world.rotation, Eigen::Quaterniond::Identity()),
            1e-12);
  EXPECT_LT(rig.cameras[0].cam_from_world.translation.norm(), 1e-12);
  const Rigid3d truth_world_from_cam0 = scene.truth[0].cam_from_world.Inverse();
  for (size_t c = 1; c < scene.truth.size(); ++c) {
    const Rigid3d truth = scene.truth[c].cam_from_world * truth_world_from_cam0;
    const Rigid3d& estimate = rig.cameras[c].cam_from_world;
    EXPECT_LT(AngularDistance(estimate.rotation, truth.rotation), 1e-6);
    EXPECT_LT((estimate.translation - truth.translation).norm(), 1e-6);
  }
}

TEST(CalibrateRig, RejectsOutliersAndStaysAccurate) {
  const double sigma = 0.3;
  RigScene scene = MakeRigScene(RigSceneOptions{.noise_px = sigma, .seed = 5});
  // Misdetect one corner in twenty by 5-20 px (as OpenCV 4.6's ChArUco interpolation can).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> shift(5.0, 20.0);
  int corrupted = 0, count = 0;
  for (RigCalibrationInput& input : scene.inputs)
    for (std::vector<CornerObservation>& frame : input.calibration.frames)
      for (CornerObservation& corner : frame)
        if (++count % 20 == 0) {
          corner.pixel.x() += shift(rng);
          ++corrupted;
        }
  RigCalibrationSummary summary;
  const Rig rig = CalibrateRig(scene.board, scene.inputs, RigCalibrationOptions(), &summary);
  int outliers = 0;
  for (const CameraCalibrationSummary& camera : summary.cameras) outliers += camera.num_outliers;
  EXPECT_GE(outliers, corrupted);
  EXPECT_LE(outliers, corrupted + 5);
  EXPECT_LT(summary.rms_px, 1.1 * sigma);
  const RigErrors errors = CompareRigs(scene.truth, rig);
  EXPECT_LT(errors.max_center_m, 0.02 * sigma);
  EXPECT_LT(errors.max_rotation_rad, 0.02 * sigma);
}

TEST(CalibrateRig, ReportsProgress) {
  const RigScene scene = MakeRigScene(RigSceneOptions{.num_cameras = 3, .num_frames = 30});
  RigCalibrationOptions options;
  std::vector<std::string> stages;
  options.progress = [&](const std::string& stage, int, int) {
    if (stages.empty() || stages.back() != stage) stages.push_back(stage);
  };
  CalibrateRig(scene.board, scene.inputs, options, nullptr);
  ASSERT_GE(stages.size(), 2u);
  EXPECT_EQ(stages.front(), "intrinsics");
  EXPECT_EQ(stages.back(), "bundle adjustment 1");  // no outliers: no second adjustment
}

}  // namespace
}  // namespace hamilton
