// CalibrateWandSession on wand sessions of the synthetic generator (synthetic/, which shares no
// estimation code with calib/): the calibrated rig against the truth and against an oracle bundle
// adjustment started at the truth and told every correspondence (three-, two- and one-marker
// wands); and bad wand sessions.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "calib/wand/calibrate_wand.h"
#include "calib/wand/wand_bundle_adjustment.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/rigid_fit.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

SyntheticSessionOptions TinyWandOptions(int wand_frames) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.seed = 7;
  options.board_take = false;
  options.wand_take = true;
  options.wand.num_frames = wand_frames;
  return options;
}

// Mean camera centre error after the rigid fit of the centres onto the truth's, metres.
double AlignedCenterError(const Rig& rig, const Rig& truth) {
  std::vector<Eigen::Vector3d> estimated, expected;
  for (const Camera& camera : rig.cameras) {
    estimated.push_back(camera.CenterInWorld());
    expected.push_back(truth.cameras[*truth.Find(camera.name)].CenterInWorld());
  }
  const Rigid3d truth_from_rig = *FitRigid(estimated, expected);
  double sum = 0.0;
  for (size_t i = 0; i < estimated.size(); ++i)
    sum += (truth_from_rig * estimated[i] - expected[i]).norm();
  return sum / estimated.size();
}

// The L-frame take's centroids of every layout marker in every camera, told by the truth: those
// within 1 px (5 sigma of the noise) of the marker's true projection, averaged.
std::vector<ControlPointObservation> OracleLFrameControls(const SyntheticSession& session) {
  std::vector<ControlPointObservation> controls;
  const std::vector<Eigen::Vector3d>& layout = session.options.lframe_markers_m;
  for (size_t c = 0; c < session.rig.cameras.size(); ++c)
    for (const Eigen::Vector3d& marker : layout) {
      const std::optional<Eigen::Vector2d> truth = session.rig.cameras[c].Project(marker);
      if (!truth) continue;
      Eigen::Vector2d sum = Eigen::Vector2d::Zero();
      int frames = 0;
      for (const std::vector<Centroid>& frame : session.lframe[c].frames)
        for (const Centroid& centroid : frame)
          if ((centroid.pixel - *truth).norm() < 1.0) sum += centroid.pixel, ++frames;
      if (frames > 0) controls.push_back({static_cast<int>(c), marker, sum / frames, frames});
    }
  return controls;
}

// The oracle: the wand bundle adjustment started at the true rig and wands, with every centroid of
// a single marker (the generator's truth) as an observation. A one-marker wand's calibration
// takes its scale and world from the L-frame inside the adjustment (control points), so its
// oracle is told the L-frame too (OracleLFrameControls), and holds no camera: both get the same
// information, the oracle the true correspondences and start.
Rig OracleRig(const SyntheticSession& session) {
  WandAdjustmentState state;
  state.cameras = session.rig.cameras;
  for (Camera& camera : state.cameras) camera.num_distortion = 4;
  for (const std::vector<Eigen::Vector3d>& markers : session.wand.markers_in_world)
    state.wands.push_back({markers.front(), markers.size() > 1
                                                ? (markers.back() - markers.front()).normalized()
                                                : Eigen::Vector3d::UnitX()});
  std::vector<WandObservation> observations;
  for (size_t c = 0; c < state.cameras.size(); ++c)
    for (size_t f = 0; f < session.wand.source[c].size(); ++f)
      for (size_t i = 0; i < session.wand.source[c][f].size(); ++i) {
        const int marker = session.wand.source[c][f][i];
        if (marker >= 0)
          observations.push_back({static_cast<int>(c), static_cast<int>(f), marker,
                                  session.wand.centroids[c].frames[f][i].pixel});
      }
  std::vector<ControlPointObservation> controls;
  if (session.options.wand.markers_m.size() == 1) {
    controls = OracleLFrameControls(session);
    state.fixed_camera = -1;
  }
  BundleAdjustmentOptions options;
  const BundleAdjustmentSummary summary =
      WandBundleAdjust(observations, session.options.wand.markers_m, options, &state, controls);
  EXPECT_TRUE(summary.usable);
  std::printf("oracle: %zu centroids, %zu control points, %s after %d iterations\n",
              observations.size(), controls.size(), summary.termination.c_str(),
              summary.iterations);
  Rig rig;
  rig.cameras = state.cameras;
  return rig;
}

class TinyWandSession : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    session_ = new SyntheticSession(GenerateSyntheticSession(TinyWandOptions(600)));
    dir_ = new fs::path(testing::TempDir() / "tiny_wand");
    WriteSyntheticSession(*session_, *dir_);
    // The estimator must not see the truth: move it out of the folder first.
    fs::rename(*dir_ / "truth", dir_->parent_path() / "tiny_wand_truth");
    summary_ = new WandCalibrationSummary();
    rig_ = new Rig(CalibrateWandSession(*dir_, WandCalibrationOptions(), summary_));
    oracle_ = new Rig(OracleRig(*session_));
  }
  static void TearDownTestSuite() {
    delete session_;
    delete dir_;
    delete summary_;
    delete rig_;
    delete oracle_;
  }
  static SyntheticSession* session_;
  static fs::path* dir_;
  static WandCalibrationSummary* summary_;
  static Rig* rig_;
  static Rig* oracle_;  // OracleRig of the session
};
SyntheticSession* TinyWandSession::session_ = nullptr;
fs::path* TinyWandSession::dir_ = nullptr;
WandCalibrationSummary* TinyWandSession::summary_ = nullptr;
Rig* TinyWandSession::rig_ = nullptr;
Rig* TinyWandSession::oracle_ = nullptr;

TEST_F(TinyWandSession, ReprojectionErrorIsTheNoiseFloor) {
  const WandCalibrationSummary& s = *summary_;
  ASSERT_EQ(rig_->cameras.size(), session_->rig.cameras.size());
  EXPECT_TRUE(s.warnings.empty());
  const double sigma = session_->options.wand.blobs.noise_px;
  // With N centroids and p free parameters the RMS of a least-squares fit tends to
  // sigma * sqrt((2N - p) / 2N): the floor.
  const double n = s.points_used;
  const double floor = sigma * std::sqrt((2.0 * n - s.num_free_parameters) / (2.0 * n));
  std::printf(
      "tiny wand: %d centroids, %d wand poses, RMS %.4f px (floor %.4f), ray %.3f mm, "
      "wand %.3f +- %.3f mm, %.2f s\n",
      s.points_used, s.frames_used, s.rms_px, floor, s.mean_ray_error_mm, s.wand_length_mean_mm,
      s.wand_length_sd_mm, s.time_s);
  EXPECT_LT(s.rms_px, 1.05 * floor);
  EXPECT_GT(s.rms_px, 0.9 * floor);  // outlier rejection trims the tails only
  EXPECT_GT(s.points_used, 0.8 * 3 * s.frames_used);
  for (const WandCameraSummary& camera : s.cameras) {
    EXPECT_TRUE(camera.calibrated) << camera.name;
    EXPECT_EQ(camera.reflections, 3) << camera.name;
    EXPECT_EQ(static_cast<int>(camera.pixels.size()), camera.points_used);
  }
  // The wand, triangulated through the rig as free points, has its length.
  EXPECT_NEAR(s.wand_length_mean_mm, 500.0, 0.2);
  ASSERT_EQ(static_cast<int>(s.wand_length_samples_mm.size()), s.wand_length_frames);
  double sum = 0.0;
  for (double l : s.wand_length_samples_mm) sum += l;
  EXPECT_NEAR(sum / s.wand_length_frames, s.wand_length_mean_mm, 1e-9);
}

// RMS over the cameras of the relative focal length error.
double FocalError(const Rig& rig, const Rig& truth) {
  double sum2 = 0.0;
  for (const Camera& t : truth.cameras) {
    const Camera& camera = rig.cameras[*rig.Find(t.name)];
    sum2 += std::pow(camera.fx() / t.fx() - 1.0, 2) + std::pow(camera.fy() / t.fy() - 1.0, 2);
  }
  return std::sqrt(sum2 / (2.0 * truth.cameras.size()));
}

TEST_F(TinyWandSession, IntrinsicsAreRecoveredFromAFirstGuessOff) {
  for (const Camera& truth : session_->rig.cameras)
    EXPECT_GT(std::abs(*session_->config.focal_px / truth.fx() - 1.0), 0.01) << truth.name;
  const double ours = FocalError(*rig_, session_->rig);
  const double best = FocalError(*oracle_, session_->rig);
  std::printf("tiny wand: focal lengths %.4f %% RMS (oracle %.4f %%)\n", 100 * ours, 100 * best);
  EXPECT_LT(ours, 1.2 * best);
}

// Without alignment the L-frame's noise moves the whole rig; the bar for that (1 mm) is
// the small preset's (SmallWandSession below). Here: the rig's shape against the oracle's.
TEST_F(TinyWandSession, CamerasLandWhereTheyAre) {
  const double ours = AlignedCenterError(*rig_, session_->rig);
  const double best = AlignedCenterError(*oracle_, session_->rig);
  std::printf("tiny wand: centres %.3f mm after alignment (oracle %.3f mm)\n", 1000 * ours,
              1000 * best);
  EXPECT_TRUE(summary_->lframe_used);
  EXPECT_LT(ours, 1.2 * best);
}

// The bars on `small` with a wand take instead of the board (seed 7, in memory): camera
// centres within 1 mm on average as calibrated (the L-frame sets the world), focal lengths within
// 0.05 %, RMS within 1.05 times the noise floor. Measured: 0.63 mm, 0.028 % (max), 0.1875 px
// against a 0.188 px floor.
TEST(SmallWandSession, MeetsTheBars) {
  SyntheticSessionOptions options = SyntheticPreset("small");
  options.seed = 7;
  options.board_take = false;
  options.wand_take = true;
  const SyntheticSession session = GenerateSyntheticSession(options);
  std::vector<WandCalibrationInput> inputs;
  for (size_t c = 0; c < session.rig.cameras.size(); ++c) {
    WandCalibrationInput& input = inputs.emplace_back();
    const Camera& truth = session.rig.cameras[c];
    const double f = *session.config.focal_px;
    Eigen::Matrix3d K;
    K << f, 0, 0.5 * (truth.width - 1), 0, f, 0.5 * (truth.height - 1), 0, 0, 1;
    input.name = truth.name;
    input.first = MakeCamera(truth.name, truth.width, truth.height, K, {}, Rigid3d());
    input.wand = session.wand.centroids[c];
    input.lframe = session.lframe[c];
    input.lframe_file = "lframe/" + truth.name + ".csv";
  }
  WandCalibrationSummary s;
  const Rig rig = CalibrateWand(session.config.wand_markers_m, session.config.lframe_markers_m,
                                inputs, WandCalibrationOptions(), &s);
  ASSERT_EQ(rig.cameras.size(), 8u);
  double centres = 0.0, focal = 0.0;
  for (const Camera& t : session.rig.cameras) {
    const Camera& camera = rig.cameras[*rig.Find(t.name)];
    centres += (camera.CenterInWorld() - t.CenterInWorld()).norm() / 8.0;
    focal = std::max(
        {focal, std::abs(camera.fx() / t.fx() - 1.0), std::abs(camera.fy() / t.fy() - 1.0)});
  }
  const double n = s.points_used;
  const double floor =
      options.wand.blobs.noise_px * std::sqrt((2.0 * n - s.num_free_parameters) / (2.0 * n));
  std::printf(
      "small wand: centres %.3f mm mean, focal %.4f %% max, RMS %.4f px (floor %.4f), "
      "%.2f s\n",
      1000 * centres, 100 * focal, s.rms_px, floor, s.time_s);
  EXPECT_LT(centres, 1e-3);
  EXPECT_LT(focal, 5e-4);
  EXPECT_LT(s.rms_px, 1.05 * floor);
}

TEST(WandSession, ACameraThatNeverSeesTheWandIsLeftOutWithAWarning) {
  const fs::path dir = testing::TempDir() / "blind";
  WriteSyntheticSession(GenerateSyntheticSession(TinyWandOptions(200)), dir);
  fs::remove(SessionPaths(dir).wand_csv("cam_03"));
  WandCalibrationSummary summary;
  const Rig rig = CalibrateWandSession(dir, WandCalibrationOptions(), &summary);
  EXPECT_EQ(rig.cameras.size(), 5u);
  EXPECT_FALSE(rig.Find("cam_03").has_value());
  ASSERT_EQ(summary.warnings.size(), 1u);
  EXPECT_NE(summary.warnings[0].find("cam_03"), std::string::npos) << summary.warnings[0];
}

TEST(WandSession, NothingToCalibrateNamesTheCameraAndFile) {
  const fs::path dir = testing::TempDir() / "none";
  WriteSyntheticSession(GenerateSyntheticSession(TinyWandOptions(100)), dir);
  for (const char* camera : {"cam_01", "cam_02", "cam_03", "cam_04", "cam_05"})
    fs::remove(SessionPaths(dir).wand_csv(camera));
  try {
    CalibrateWandSession(dir, WandCalibrationOptions(), nullptr);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), SessionPaths(dir).wand_csv("cam_01").string());
    EXPECT_NE(std::string(e.what()).find("cam_01"), std::string::npos) << e.what();
  }
}

// Rewrites session.toml's [lframe] layout.
void SetLayout(const fs::path& dir, const std::vector<Eigen::Vector3d>& layout) {
  SessionConfig config = ReadSessionToml(SessionPaths(dir).session_toml());
  config.lframe_markers_m = layout;
  WriteSessionToml(SessionPaths(dir).session_toml(), config);
}

// Expects CalibrateWandSession(dir) to throw an InputError naming `file` that mentions `what`.
void ExpectCalibrationError(const fs::path& dir, const fs::path& file, const std::string& what) {
  try {
    CalibrateWandSession(dir, WandCalibrationOptions(), nullptr);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
}

TEST(WandSession, AnLFrameNotFoundOrAmbiguousNamesTheFolder) {
  const fs::path dir = testing::TempDir() / "lframe";
  SyntheticSessionOptions options = TinyWandOptions(200);
  // A square of four markers: every rotation and reflection of it matches its distances.
  options.lframe_markers_m = {
      {0.0, 0.0, 0.012}, {0.3, 0.0, 0.012}, {0.3, 0.3, 0.012}, {0.0, 0.3, 0.012}};
  WriteSyntheticSession(GenerateSyntheticSession(options), dir);
  ExpectCalibrationError(dir, SessionPaths(dir).lframe_dir(), "ambiguous");
  // A layout that is not the one on the floor.
  SetLayout(dir, {{0.0, 0.0, 0.012}, {0.5, 0.0, 0.012}, {0.0, 0.4, 0.012}});
  ExpectCalibrationError(dir, SessionPaths(dir).lframe_dir(), "not found");
}

TEST(WandSession, MissingTablesAreNamed) {
  const fs::path dir = testing::TempDir() / "tables";
  WriteSyntheticSession(GenerateSyntheticSession(TinyWandOptions(50)), dir);
  const SessionConfig good = ReadSessionToml(SessionPaths(dir).session_toml());
  SessionConfig config = good;
  config.focal_px.reset();
  WriteSessionToml(SessionPaths(dir).session_toml(), config);
  ExpectCalibrationError(dir, SessionPaths(dir).session_toml(), "[intrinsics].focal_px");
  config = good;
  config.wand_markers_m.clear();
  WriteSessionToml(SessionPaths(dir).session_toml(), config);
  ExpectCalibrationError(dir, SessionPaths(dir).session_toml(), "[wand].markers_m");
  config = good;
  config.lframe_markers_m.clear();
  WriteSessionToml(SessionPaths(dir).session_toml(), config);
  ExpectCalibrationError(dir, SessionPaths(dir).session_toml(), "[lframe].markers_m");
}

// calibration/intrinsics.toml is the first guess when present: [intrinsics] is then not needed.
TEST(WandSession, IntrinsicsTomlIsTheFirstGuess) {
  const fs::path dir = testing::TempDir() / "known";
  const SyntheticSession session = GenerateSyntheticSession(TinyWandOptions(200));
  WriteSyntheticSession(session, dir);
  Rig known = session.rig;  // intrinsics known beforehand; their poses are ignored
  for (Camera& camera : known.cameras) camera.cam_from_world = Rigid3d();
  WriteRigToml(SessionPaths(dir).intrinsics_toml(), known);
  SessionConfig config = ReadSessionToml(SessionPaths(dir).session_toml());
  config.focal_px.reset();
  WriteSessionToml(SessionPaths(dir).session_toml(), config);
  WandCalibrationSummary summary;
  const Rig rig = CalibrateWandSession(dir, WandCalibrationOptions(), &summary);
  ASSERT_EQ(rig.cameras.size(), session.rig.cameras.size());
  EXPECT_TRUE(summary.lframe_used);
  EXPECT_LT(FocalError(rig, session.rig), 1e-3);
}

// One- and two-marker wands on tiny (600 frames, seed 7): the calibration of the session folder,
// its truth moved out, against the oracle on the same data.
struct ShortWandRun {
  SyntheticSession session;
  WandCalibrationSummary summary;
  Rig rig;
  Rig oracle;
};

const ShortWandRun& ShortWandRunOf(int num_markers) {
  static std::map<int, std::unique_ptr<ShortWandRun>> runs;
  std::unique_ptr<ShortWandRun>& run = runs[num_markers];
  if (run) return *run;
  SyntheticSessionOptions options = TinyWandOptions(600);
  options.wand.markers_m = StandardWandMarkers(num_markers);
  run = std::make_unique<ShortWandRun>();
  run->session = GenerateSyntheticSession(options);
  const fs::path dir = testing::TempDir() / ("tiny_wand_" + std::to_string(num_markers));
  WriteSyntheticSession(run->session, dir);
  fs::remove_all(dir.parent_path() / (dir.filename().string() + "_truth"));
  fs::rename(dir / "truth", dir.parent_path() / (dir.filename().string() + "_truth"));
  run->rig = CalibrateWandSession(dir, WandCalibrationOptions(), &run->summary);
  run->oracle = OracleRig(run->session);
  return *run;
}

// The RMS of the fit at the noise floor (as ReprojectionErrorIsTheNoiseFloor), every camera in.
void ExpectNoiseFloor(const ShortWandRun& run, int num_markers) {
  const WandCalibrationSummary& s = run.summary;
  ASSERT_EQ(run.rig.cameras.size(), run.session.rig.cameras.size());
  EXPECT_TRUE(s.warnings.empty());
  EXPECT_TRUE(s.lframe_used);
  const double n = s.points_used;
  const double floor = run.session.options.wand.blobs.noise_px *
                       std::sqrt((2.0 * n - s.num_free_parameters) / (2.0 * n));
  std::printf("tiny %d-marker wand: %d centroids, %d wand poses, RMS %.4f px (floor %.4f)\n",
              num_markers, s.points_used, s.frames_used, s.rms_px, floor);
  EXPECT_LT(s.rms_px, 1.05 * floor);
  EXPECT_GT(s.rms_px, 0.9 * floor);
  EXPECT_GT(s.points_used, 0.5 * num_markers * s.frames_used);
}

// Mean camera centre error as calibrated (no alignment), metres.
double CenterError(const Rig& rig, const Rig& truth) {
  double sum = 0.0;
  for (const Camera& camera : rig.cameras)
    sum +=
        (camera.CenterInWorld() - truth.cameras[*truth.Find(camera.name)].CenterInWorld()).norm();
  return sum / rig.cameras.size();
}

// Mean camera centre error after the similarity (scale, then rigid fit) of the centres onto the
// truth's, metres; `scale` gets truth / rig.
double SimilarCenterError(const Rig& rig, const Rig& truth, double* scale) {
  std::vector<Eigen::Vector3d> estimated, expected;
  Eigen::Vector3d mean_e = Eigen::Vector3d::Zero(), mean_t = Eigen::Vector3d::Zero();
  for (const Camera& camera : rig.cameras) {
    estimated.push_back(camera.CenterInWorld());
    expected.push_back(truth.cameras[*truth.Find(camera.name)].CenterInWorld());
    mean_e += estimated.back() / rig.cameras.size();
    mean_t += expected.back() / rig.cameras.size();
  }
  double spread_e = 0.0, spread_t = 0.0;
  for (size_t i = 0; i < estimated.size(); ++i) {
    spread_e += (estimated[i] - mean_e).squaredNorm();
    spread_t += (expected[i] - mean_t).squaredNorm();
  }
  *scale = std::sqrt(spread_t / spread_e);
  for (Eigen::Vector3d& e : estimated) e *= *scale;
  const Rigid3d truth_from_rig = *FitRigid(estimated, expected);
  double sum = 0.0;
  for (size_t i = 0; i < estimated.size(); ++i)
    sum += (truth_from_rig * estimated[i] - expected[i]).norm();
  return sum / estimated.size();
}

TEST(TinyTwoMarkerWand, MatchesTheOracle) {
  const ShortWandRun& run = ShortWandRunOf(2);
  ExpectNoiseFloor(run, 2);
  const double ours = AlignedCenterError(run.rig, run.session.rig);
  const double best = AlignedCenterError(run.oracle, run.session.rig);
  const double focal = FocalError(run.rig, run.session.rig);
  const double focal_best = FocalError(run.oracle, run.session.rig);
  std::printf(
      "tiny 2-marker wand: centres %.3f mm (oracle %.3f), focal %.4f %% (oracle %.4f %%), "
      "wand %.3f +- %.3f mm\n",
      1000 * ours, 1000 * best, 100 * focal, 100 * focal_best, run.summary.wand_length_mean_mm,
      run.summary.wand_length_sd_mm);
  EXPECT_LT(ours, 1.2 * best);
  EXPECT_LT(focal, 1.2 * focal_best);
  EXPECT_NEAR(run.summary.wand_length_mean_mm, 500.0, 0.2);
}

// A one-marker wand: every camera calibrated from free points at the noise floor, the L-frame
// giving the scale and the world, no wand length.
TEST(TinyOneMarkerWand, FitsAtTheNoiseFloorWithTheLFramesScale) {
  const ShortWandRun& run = ShortWandRunOf(1);
  ExpectNoiseFloor(run, 1);
  EXPECT_EQ(run.summary.wand_length_frames, 0);
  EXPECT_TRUE(run.summary.wand_length_samples_mm.empty());
}

// The one-marker rig against the oracle with the same information (the wand's centroids and the
// L-frame's, OracleRig): its shape (camera centres after a similarity), its scale and its focal
// lengths within 1.2 times the oracle's errors, as the three-marker bar asks; the centres as
// calibrated are printed (the L-frame sets the world for both).
// The scale's bar is the oracle's too. It was a bound from the L-frame's noise alone (each marker
// averages lframe_frames frames of the centroid noise, noise / sqrt(frames) / f * 5 m in one view,
// three of those over the layout's shortest distance: 0.053 %), which the oracle itself misses
// (-0.12 % on this session): a 0.45 m frame at 4-5 m gives the rig its scale through the focal
// lengths (depth = f * size / pixels), which free points leave uncertain by about 0.1 %.
// Before the L-frame joined the adjustment (docs/wand_calibration.md): 13.3 mm against an
// oracle without the L-frame of 8.5 mm, the scale 0.35 % off, focal lengths 0.49 % (0.32 %).
TEST(TinyOneMarkerWand, MatchesTheOracleUpToTheLFramesScale) {
  const ShortWandRun& run = ShortWandRunOf(1);
  double scale = 0.0, oracle_scale = 0.0;
  const double ours = SimilarCenterError(run.rig, run.session.rig, &scale);
  const double best = SimilarCenterError(run.oracle, run.session.rig, &oracle_scale);
  const double focal = FocalError(run.rig, run.session.rig);
  const double focal_best = FocalError(run.oracle, run.session.rig);
  std::printf(
      "tiny 1-marker wand: centres %.3f mm after a similarity (oracle %.3f), %.3f mm as "
      "calibrated (oracle %.3f), scale error %.4f %% (oracle %.4f %%), focal %.4f %% (oracle "
      "%.4f %%), %s after %d iterations\n",
      1000 * ours, 1000 * best, 1000 * CenterError(run.rig, run.session.rig),
      1000 * CenterError(run.oracle, run.session.rig), 100 * (scale - 1.0),
      100 * (oracle_scale - 1.0), 100 * focal, 100 * focal_best, run.summary.termination.c_str(),
      run.summary.iterations);
  EXPECT_LT(ours, 1.2 * best);
  EXPECT_LT(focal, 1.2 * focal_best);
  EXPECT_LT(std::abs(scale - 1.0), 1.2 * std::abs(oracle_scale - 1.0));
}

TEST(WandSession, AOneMarkerWandNeedsTheLFrame) {
  const fs::path dir = testing::TempDir() / "one_marker";
  SyntheticSessionOptions options = TinyWandOptions(100);
  options.wand.markers_m = StandardWandMarkers(1);
  WriteSyntheticSession(GenerateSyntheticSession(options), dir);
  fs::remove_all(SessionPaths(dir).lframe_dir());
  ExpectCalibrationError(dir, SessionPaths(dir).lframe_dir(), "one-marker wand");
}

}  // namespace
}  // namespace hamilton
