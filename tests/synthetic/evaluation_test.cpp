// The evaluation is the yardstick of every bar: these tests build results with known errors and
// check that each figure comes out as constructed.
#include "synthetic/evaluation/evaluation.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "tests/testing.h"

namespace hamilton {
namespace {

// Truth: `markers` markers 0.1 m apart on a line moving along y, `frames` frames.
MarkerTrajectories LineTruth(int markers, int frames) {
  MarkerTrajectories truth;
  truth.rate_hz = 100.0;
  for (int m = 0; m < markers; ++m) truth.labels.push_back("M" + std::to_string(m));
  truth.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < markers; ++m)
      truth.Set(f, m, Eigen::Vector3d(0.1 * m, 0.01 * f, 1.0), 0.0f);
  return truth;
}

TEST(EvaluateReconstruction, PerfectOutputScoresPerfectly) {
  const MarkerTrajectories truth = LineTruth(4, 50);
  MarkerTrajectories output = truth;
  for (float& r : output.residuals) r = 0.0005f;
  const ReconstructionEvaluation e = EvaluateReconstruction(output, truth, {});
  EXPECT_DOUBLE_EQ(e.marker_rmse_mm, 0.0);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
  EXPECT_DOUBLE_EQ(e.label_accuracy, 1.0);
  EXPECT_EQ(e.swaps, 0);
  EXPECT_TRUE(e.matched_by_name);
}

TEST(EvaluateReconstruction, RmseMatchesInjectedOffset) {
  const MarkerTrajectories truth = LineTruth(3, 40);
  MarkerTrajectories output = truth;
  for (Eigen::Vector3d& p : output.positions) p += Eigen::Vector3d(0.0003, 0.0, 0.0004);  // 0.5 mm
  for (float& r : output.residuals) r = 0.001f;
  const ReconstructionEvaluation e = EvaluateReconstruction(output, truth, {});
  EXPECT_NEAR(e.marker_rmse_mm, 0.5, 1e-9);
}

TEST(EvaluateReconstruction, PerFrameErrorFollowsTheInjectedOffsets) {
  const MarkerTrajectories truth = LineTruth(3, 20);
  MarkerTrajectories output = truth;
  for (float& r : output.residuals) r = 0.001f;
  // Frame f: every marker 0.1 * f mm off along x; frame 7 missing altogether.
  for (int f = 0; f < 20; ++f)
    for (int m = 0; m < 3; ++m) output.positions[output.Index(f, m)].x() += 1e-4 * f;
  for (int m = 0; m < 3; ++m) output.residuals[output.Index(7, m)] = -1.0f;
  const ReconstructionEvaluation e = EvaluateReconstruction(output, truth, {});
  ASSERT_EQ(e.marker_rmse_per_frame_mm.size(), 20u);
  EXPECT_TRUE(std::isnan(e.marker_rmse_per_frame_mm[7]));
  for (int f : {0, 3, 19}) EXPECT_NEAR(e.marker_rmse_per_frame_mm[f], 0.1 * f, 1e-9) << f;
}

TEST(EvaluateReconstruction, SwapAndWrongLabelsAreCounted) {
  const MarkerTrajectories truth = LineTruth(3, 20);
  MarkerTrajectories output = truth;
  for (float& r : output.residuals) r = 0.001f;
  // From frame 10 on, labels M0 and M1 are exchanged.
  for (int f = 10; f < 20; ++f) {
    output.positions[output.Index(f, 0)] = truth.At(f, 1);
    output.positions[output.Index(f, 1)] = truth.At(f, 0);
  }
  const ReconstructionEvaluation e = EvaluateReconstruction(output, truth, {});
  EXPECT_EQ(e.swaps, 2);
  EXPECT_NEAR(e.label_accuracy, (60.0 - 20.0) / 60.0, 1e-12);
  EXPECT_NEAR(e.coverage, 40.0 / 60.0, 1e-12);
}

TEST(EvaluateReconstruction, GhostShareCountsSamplesThatFollowNoTrueMarker) {
  const MarkerTrajectories truth = LineTruth(2, 10);
  MarkerTrajectories output = truth;
  output.labels.push_back("U001");
  output.Resize(10);
  for (int f = 0; f < 10; ++f)
    for (int m = 0; m < 2; ++m) output.Set(f, m, truth.At(f, m), 0.001f);
  // An unlabelled track 5 cm off marker 0 in frames 0..4 (5 of 25 samples), and one sample of
  // marker 1 replaced by a ghost 2 cm away: 6 of 25 output samples follow no true marker.
  for (int f = 0; f < 5; ++f)
    output.Set(f, 2, truth.At(f, 0) + Eigen::Vector3d(0, 0, 0.05), 0.001f);
  output.Set(7, 1, truth.At(7, 1) + Eigen::Vector3d(0.02, 0, 0), 0.001f);
  const ReconstructionEvaluation e = EvaluateReconstruction(output, truth, {});
  EXPECT_EQ(e.output_samples, 25);
  EXPECT_NEAR(e.ghost_share, 6.0 / 25.0, 1e-12);
  EXPECT_DOUBLE_EQ(EvaluateReconstruction(truth, truth, {}).ghost_share, 0.0);
}

TEST(EvaluateReconstruction, CoverageCountsOnlySamplesSeenTwice) {
  const MarkerTrajectories truth = LineTruth(2, 10);
  MarkerTrajectories output = truth;
  for (float& r : output.residuals) r = 0.001f;
  std::vector<int> views(20, 3);
  // Marker 1 is seen by one camera in frames 0..4, and missing from the output there.
  for (int f = 0; f < 5; ++f) {
    views[truth.Index(f, 1)] = 1;
    output.Set(f, 1, Eigen::Vector3d::Constant(NAN), -1.0f);
  }
  const ReconstructionEvaluation e = EvaluateReconstruction(output, truth, views);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
  EXPECT_EQ(e.truth_samples, 15);
}

TEST(EvaluateReconstruction, UnlabelledTracksAreMatchedByPosition) {
  const MarkerTrajectories truth = LineTruth(3, 30);
  MarkerTrajectories output;
  output.rate_hz = truth.rate_hz;
  output.labels = {"T1", "T2", "T3"};
  output.Resize(30);
  for (int f = 0; f < 30; ++f)
    for (int m = 0; m < 3; ++m) output.Set(f, m, truth.At(f, 2 - m), 0.001f);
  const ReconstructionEvaluation e = EvaluateReconstruction(output, truth, {});
  EXPECT_FALSE(e.matched_by_name);
  EXPECT_DOUBLE_EQ(e.label_accuracy, 1.0);
  EXPECT_DOUBLE_EQ(e.coverage, 1.0);
  EXPECT_EQ(e.swaps, 0);
}

Rig TwoCameraRig() {
  Rig rig;
  for (int i = 0; i < 2; ++i) {
    Camera c = MakeCamera("cam_0" + std::to_string(i + 1), 1280, 1024,
                          (Eigen::Matrix3d() << 1100, 0, 640, 0, 1100, 512, 0, 0, 1).finished(),
                          {0, 0, 0, 0, 0},
                          Rigid3d(Eigen::Quaterniond::Identity(), Eigen::Vector3d(i, 0, 4)));
    rig.cameras.push_back(c);
  }
  return rig;
}

TEST(EvaluateCalibration, ReportsConstructedErrors) {
  const Rig truth = TwoCameraRig();
  Rig estimated = truth;
  // Camera 2: centre moved by 3 mm, rotated by 0.2 deg, focal +0.1 %.
  Camera& c = estimated.cameras[1];
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.2 * M_PI / 180, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d centre = c.CenterInWorld() + Eigen::Vector3d(0.003, 0, 0);
  c.cam_from_world.rotation = turn * c.cam_from_world.rotation;
  c.cam_from_world.translation = -(c.cam_from_world.rotation * centre);
  c.intrinsics[kFx] *= 1.001;
  const CalibrationEvaluation e = EvaluateCalibration(estimated, truth);
  EXPECT_NEAR(e.camera_position_error_mm.max, 3.0, 1e-9);
  EXPECT_NEAR(e.camera_position_error_mm.mean, 1.5, 1e-9);
  EXPECT_NEAR(e.camera_rotation_error_deg.max, 0.2, 1e-9);
  EXPECT_NEAR(e.focal_error_pct.max, 0.1, 1e-9);
  EXPECT_NEAR(e.focal_error_pct.mean, 0.1 / 4, 1e-9);
}

TEST(EvaluateSolve, GeodesicAngleOfKnownRotationError) {
  Skeleton skeleton;
  skeleton.segments = {{"root", -1, Eigen::Vector3d(0, 0, 1)},
                       {"arm", 0, Eigen::Vector3d(0.3, 0, 0)},
                       {"hand", 1, Eigen::Vector3d(0.3, 0, 0)}};
  skeleton.markers = {{"A", 0, Eigen::Vector3d(0, 0.1, 0)},
                      {"B", 1, Eigen::Vector3d(0.1, 0, 0.05)}};
  JointsTake truth{{"root", "arm", "hand"}, {}}, solved = truth;
  MarkerTrajectories observed;
  observed.labels = {"A", "B"};
  observed.Resize(10);
  for (int f = 0; f < 10; ++f) {
    SkeletonPose pose = SkeletonPose::Rest(skeleton);
    truth.poses.push_back(pose);
    const std::vector<Eigen::Vector3d> markers = MarkerPositions(skeleton, pose);
    for (int m = 0; m < 2; ++m) observed.Set(f, m, markers[m], 0.001f);
    pose.rotations[1] = Eigen::AngleAxisd(1.0 * M_PI / 180, Eigen::Vector3d::UnitZ());
    pose.rotations[2] = Eigen::AngleAxisd(30.0 * M_PI / 180, Eigen::Vector3d::UnitZ());
    solved.poses.push_back(pose);
  }
  const SolveEvaluation e = EvaluateSolve(skeleton, solved, truth, observed);
  // "hand" carries no marker and nothing below it does: unobserved, left out.
  ASSERT_EQ(e.unobserved_segments.size(), 1u);
  EXPECT_EQ(e.unobserved_segments[0], "hand");
  EXPECT_NEAR(e.joint_angle_max_deg, 1.0, 1e-9);
  EXPECT_NEAR(e.joint_angle_rmse_deg, std::sqrt(1.0 / 2.0), 1e-9);
  // Every frame has the same error: the per-frame RMS over root (0) and arm (1 degree).
  ASSERT_EQ(e.joint_angle_rmse_per_frame_deg.size(), 10u);
  for (double angle : e.joint_angle_rmse_per_frame_deg) EXPECT_NEAR(angle, std::sqrt(0.5), 1e-9);
  // Marker B turns by 1 degree about the arm joint's Z axis, 0.1 m from it; marker A stays.
  const double lever = Eigen::Vector2d(0.1, 0.0).norm();
  EXPECT_NEAR(e.marker_residual_rmse_mm,
              1000.0 * 2 * lever * std::sin(0.5 * M_PI / 180) / std::sqrt(2.0), 1e-6);
}

TEST(Evaluation, JsonHasEveryKeyAndNullsForStagesNotRun) {
  SessionEvaluation e;
  e.reconstruction = ReconstructionEvaluation{};
  const std::string json = EvaluationToJson(e);
  for (const char* key :
       {"\"calibration\"", "\"reprojection_rms_px\": null", "\"camera_position_error_mm\"",
        "\"marker_rmse_mm\"", "\"coverage\"", "\"label_accuracy\"", "\"swaps\": 0",
        "\"ghost_share\": 0", "\"swaps_repaired\": null", "\"joint_angle_rmse_deg\": null",
        "\"marker_residual_rmse_mm\": null", "\"timing\"", "\"realtime_factor\": null"})
    EXPECT_NE(json.find(key), std::string::npos) << key << "\n" << json;
}

TEST(Evaluation, TimingRoundTripAndRealtimeFactor) {
  TimingEvaluation t;
  t.calibrate_s = 1.5;
  t.reconstruct_s = 0.5;
  t.solve_s = 0.5;
  t.frames = 480;
  t.rate_hz = 240.0;
  const std::filesystem::path path = testing::TempDir() / "timing.toml";
  WriteTiming(path, t);
  const TimingEvaluation back = ReadTiming(path);
  EXPECT_DOUBLE_EQ(*back.calibrate_s, 1.5);
  EXPECT_EQ(back.frames, 480);
  ASSERT_TRUE(back.realtime_factor.has_value());
  EXPECT_DOUBLE_EQ(*back.realtime_factor, 2.0);  // 2 s of take in 1 s
}

}  // namespace
}  // namespace hamilton
