// The whole chain on the `tiny` synthetic session: synth -> calibrate -> reconstruct -> solve ->
// evaluate, through the same library calls as `hamilton run`. The estimators read only the session
// folder (never truth/); the evaluation compares with truth/. Tolerances come from the noise the
// generator injects, propagated as written next to each assertion.
#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "calib/calibrate_rig.h"
#include "core/io/text_io.h"
#include "reconstruct/reconstruct_session.h"
#include "solve/solve_session.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// The 3D error that triangulating one marker from its views leaves, mm: the centroid noise
// sigma_px seen at depth z with focal f moves the point by sigma_px * z / f along each of the two
// image axes of each view; n views average it down by sqrt(n), and the depth axis is constrained by
// the spread of the views about as well as the other two, so sqrt(3) axes count.
double ExpectedTriangulationErrorMm(const SyntheticSession& session) {
  double depth_sum = 0.0, focal_sum = 0.0, views_sum = 0.0;
  long samples = 0;
  const MarkerTrajectories& truth = session.markers;
  for (int f = 0; f < truth.num_frames; f += 10)
    for (int m = 0; m < truth.num_markers(); ++m) {
      int views = 0;
      for (const Camera& camera : session.rig.cameras) {
        const Eigen::Vector3d p = camera.cam_from_world * truth.At(f, m);
        if (p.z() <= 0) continue;
        depth_sum += p.z();
        focal_sum += camera.fx();
        ++views;
      }
      views_sum += views;
      samples += views > 0 ? 1 : 0;
    }
  const double mean_views = views_sum / samples;
  const double depth_over_focal = depth_sum / focal_sum;
  return 1000.0 * session.options.capture.noise_px * depth_over_focal * std::sqrt(3.0 / mean_views);
}

class TinyPipeline : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // One folder per process: ctest runs every test of the suite in a process of its own, in
    // parallel, and each runs the whole chain.
    dir_ = new std::filesystem::path(std::string(HAMILTON_BINARY_DIR "/test_tmp/e2e_tiny_") +
                                     std::to_string(::getpid()));
    std::filesystem::remove_all(*dir_);
    session_ = new SyntheticSession(GenerateSyntheticSession(SyntheticPreset("tiny")));
    WriteSyntheticSession(*session_, *dir_);

    RigCalibrationOptions calibration;
    calibration_ = new RigCalibrationSummary;
    WriteRigToml(SessionPaths(*dir_).rig_toml(),
                 CalibrateSession(*dir_, calibration, calibration_));
    reconstruction_ = new ReconstructSummary(ReconstructSession(*dir_));
    solve_ = new SolveSessionSummary(SolveSession(*dir_));
    evaluation_ = new SessionEvaluation(EvaluateSessionDir(*dir_));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
    delete session_;
    delete calibration_;
    delete reconstruction_;
    delete solve_;
    delete evaluation_;
  }
  static std::filesystem::path* dir_;
  static SyntheticSession* session_;
  static RigCalibrationSummary* calibration_;
  static ReconstructSummary* reconstruction_;
  static SolveSessionSummary* solve_;
  static SessionEvaluation* evaluation_;
};

std::filesystem::path* TinyPipeline::dir_ = nullptr;
SyntheticSession* TinyPipeline::session_ = nullptr;
RigCalibrationSummary* TinyPipeline::calibration_ = nullptr;
ReconstructSummary* TinyPipeline::reconstruction_ = nullptr;
SolveSessionSummary* TinyPipeline::solve_ = nullptr;
SessionEvaluation* TinyPipeline::evaluation_ = nullptr;

TEST_F(TinyPipeline, CalibrationResidualMatchesTheCornerNoise) {
  ASSERT_TRUE(evaluation_->calibration.has_value());
  // With N corners (2N residuals) and p free parameters, the RMS of a least-squares fit of
  // Gaussian noise sigma is sigma * sqrt((2N - p) / 2N). The bar: within 10 %.
  const double sigma = session_->options.calibration.noise_px;
  const double n2 = 2.0 * calibration_->num_observations;
  const double expected = sigma * std::sqrt((n2 - calibration_->num_free_parameters) / n2);
  EXPECT_NEAR(calibration_->rms_px, expected, 0.10 * expected);
  EXPECT_TRUE(calibration_->floor_used);
}

TEST_F(TinyPipeline, CamerasLandWhereTheyAreWithoutAlignment) {
  const CalibrationEvaluation& c = *evaluation_->calibration;
  // The bars for `small` (2 mm, 0.1 deg, 0.2 %); tiny has a third of the board views and
  // 6 cameras instead of 8, so its errors are larger by about sqrt(3): 3.5 mm, 0.17 deg, 0.35 %.
  EXPECT_LT(c.camera_position_error_mm.max, 3.5);
  EXPECT_LT(c.camera_rotation_error_deg.max, 0.17);
  EXPECT_LT(c.focal_error_pct.max, 0.35);
}

TEST_F(TinyPipeline, MarkersAreReconstructedAndLabelled) {
  ASSERT_TRUE(evaluation_->reconstruction.has_value());
  const ReconstructionEvaluation& r = *evaluation_->reconstruction;
  const double expected_mm = ExpectedTriangulationErrorMm(*session_);
  RecordProperty("expected_triangulation_error_mm", std::to_string(expected_mm));
  // The calibration's own error adds to the triangulation noise: allow twice the noise figure.
  EXPECT_LT(r.marker_rmse_mm, 2.0 * expected_mm) << "noise figure " << expected_mm << " mm";
  EXPECT_TRUE(r.matched_by_name);
  EXPECT_GE(r.coverage, 0.98);
  EXPECT_GE(r.label_accuracy, 0.995);
  EXPECT_EQ(r.swaps, 0);
}

TEST_F(TinyPipeline, JointRotationsAreRecovered) {
  ASSERT_TRUE(evaluation_->solve.has_value());
  const SolveEvaluation& s = *evaluation_->solve;
  // The bars: joint angles within 1 deg RMS, model markers within 2 mm RMS of the
  // reconstructed ones (whose own error is the reconstruction's RMSE, < 1 mm).
  EXPECT_LT(s.joint_angle_rmse_deg, 1.0);
  EXPECT_LT(s.marker_residual_rmse_mm, 2.0);
  EXPECT_EQ(solve_->solve.solved_frames, solve_->solve.frames);
}

TEST_F(TinyPipeline, ResultsAreWrittenInTheSessionFolder) {
  const SessionPaths paths(*dir_);
  for (const char* name : {"markers.c3d", "markers.trc", "joints.csv", "motion.bvh"})
    EXPECT_TRUE(std::filesystem::exists(paths.results() / name)) << name;
  EXPECT_EQ(reconstruction_->frames, session_->config.frames);
}

}  // namespace
}  // namespace hamilton
