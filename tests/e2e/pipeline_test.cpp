// The whole chain on the `tiny` synthetic session: synth -> calibrate -> subject calibration from
// the static take -> reconstruct -> solve -> evaluate, through the same library calls as
// `hamilton run`; and, for comparison, the same session given the true skeleton (a copy of
// truth/skeleton.toml, as a test of the other stages would give it). The estimators read only the
// session folder (never truth/); the evaluation compares with truth/. Tolerances come from the
// noise the generator injects, propagated as written next to each assertion.
#include <cmath>
#include <filesystem>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "app/session_subject.h"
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
    // The copy that gets the true skeleton, before the subject is calibrated.
    true_skeleton_dir_ = new std::filesystem::path(dir_->string() + "_true_skeleton");
    std::filesystem::remove_all(*true_skeleton_dir_);
    std::filesystem::copy(*dir_, *true_skeleton_dir_, std::filesystem::copy_options::recursive);
    std::filesystem::copy_file(*true_skeleton_dir_ / "truth" / "skeleton.toml",
                               *true_skeleton_dir_ / "skeleton.toml");

    subject_ = new SessionSubjectSummary(CalibrateSessionSubject(*dir_));
    reconstruction_ = new ReconstructSummary(ReconstructSession(*dir_));
    solve_ = new SolveSessionSummary(SolveSession(*dir_));
    evaluation_ = new SessionEvaluation(EvaluateSessionDir(*dir_));

    ReconstructSession(*true_skeleton_dir_);
    SolveSession(*true_skeleton_dir_);
    true_skeleton_evaluation_ = new SessionEvaluation(EvaluateSessionDir(*true_skeleton_dir_));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    std::filesystem::remove_all(*true_skeleton_dir_);
    delete dir_;
    delete true_skeleton_dir_;
    delete subject_;
    delete true_skeleton_evaluation_;
    delete session_;
    delete calibration_;
    delete reconstruction_;
    delete solve_;
    delete evaluation_;
  }
  static std::filesystem::path* dir_;
  static std::filesystem::path* true_skeleton_dir_;
  static SessionSubjectSummary* subject_;
  static SessionEvaluation* true_skeleton_evaluation_;
  static SyntheticSession* session_;
  static RigCalibrationSummary* calibration_;
  static ReconstructSummary* reconstruction_;
  static SolveSessionSummary* solve_;
  static SessionEvaluation* evaluation_;
};

std::filesystem::path* TinyPipeline::dir_ = nullptr;
std::filesystem::path* TinyPipeline::true_skeleton_dir_ = nullptr;
SessionSubjectSummary* TinyPipeline::subject_ = nullptr;
SessionEvaluation* TinyPipeline::true_skeleton_evaluation_ = nullptr;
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

TEST_F(TinyPipeline, TheSubjectIsCalibratedFromTheStaticTake) {
  EXPECT_TRUE(subject_->reconstructed);
  EXPECT_EQ(subject_->labelled_markers, subject_->model_markers);  // every marker labelled
  EXPECT_EQ(subject_->static_frames, 120);
  ASSERT_TRUE(evaluation_->skeleton.has_value());
  ASSERT_TRUE(evaluation_->reconstruction.has_value());
  const SkeletonEvaluation& k = *evaluation_->skeleton;
  EXPECT_EQ(k.segments, 21);
  EXPECT_EQ(k.markers, 45);
  // A joint centre is a mean of markers, or one marker moved by a measured length: its error is
  // about one marker's reconstruction error r (measured on the capture, calibration errors
  // included; averaging over the static frames removes only the noise part). A length or an offset
  // is a difference of two such points (sqrt(2) r); the measurements' rounding (0.1 mm, halved by
  // the widths) adds up to 0.05 mm. Bound: 2 r + 0.05 mm.
  const double bound_mm = 2.0 * evaluation_->reconstruction->marker_rmse_mm + 0.05;
  EXPECT_LT(k.segment_length_rms_mm, bound_mm);
  EXPECT_LT(k.marker_offset_rms_mm, bound_mm);
  std::printf("subject: segment lengths %.3f mm RMS, marker offsets %.3f mm RMS (bound %.3f)\n",
              k.segment_length_rms_mm, k.marker_offset_rms_mm, bound_mm);
}

TEST_F(TinyPipeline, TheCalibratedSkeletonSolvesAsWellAsTheTrueOne) {
  ASSERT_TRUE(evaluation_->solve.has_value());
  ASSERT_TRUE(true_skeleton_evaluation_->solve.has_value());
  const double calibrated = evaluation_->solve->joint_angle_rmse_deg;
  const double truth = true_skeleton_evaluation_->solve->joint_angle_rmse_deg;
  // The bar (on `small`): within 1.25 x of the same run given the true skeleton.
  EXPECT_LT(calibrated, 1.25 * truth);
  std::printf("joint angles: %.3f deg RMS calibrated, %.3f with the true skeleton (%.3f x)\n",
              calibrated, truth, calibrated / truth);
}

TEST_F(TinyPipeline, ResultsAreWrittenInTheSessionFolder) {
  const SessionPaths paths(*dir_);
  EXPECT_TRUE(std::filesystem::exists(paths.skeleton_toml()));
  for (const char* name : {"markers.c3d", "markers.trc", "joints.csv", "motion.bvh", "static.trc"})
    EXPECT_TRUE(std::filesystem::exists(paths.results() / name)) << name;
  EXPECT_EQ(reconstruction_->frames, session_->config.frames);
}

}  // namespace
}  // namespace hamilton
