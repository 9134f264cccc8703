// CalibrateSession on the synthetic generator's sessions (synthetic/, an independent writer of the
// session format) and on bad session folders.

#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "calib/calibrate_rig.h"
#include "calib/pose_averaging.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/rotation/conversions.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

struct Errors {
  double max_center_m = 0.0, max_rotation_deg = 0.0, max_focal_pct = 0.0;
};

// Compares without any alignment: the floor board sets the world frame.
Errors Compare(const Rig& truth, const Rig& rig) {
  Errors errors;
  EXPECT_EQ(rig.cameras.size(), truth.cameras.size());
  for (const Camera& t : truth.cameras) {
    const std::optional<int> index = rig.Find(t.name);
    if (!index) {
      ADD_FAILURE() << "camera " << t.name << " missing";
      continue;
    }
    const Camera& e = rig.cameras[*index];
    errors.max_center_m =
        std::max(errors.max_center_m, (e.CenterInWorld() - t.CenterInWorld()).norm());
    errors.max_rotation_deg = std::max(
        errors.max_rotation_deg,
        AngularDistance(e.cam_from_world.rotation, t.cam_from_world.rotation) * 180 / M_PI);
    errors.max_focal_pct = std::max(errors.max_focal_pct, 100.0 * std::abs(e.fx() / t.fx() - 1.0));
  }
  return errors;
}

class TinySession : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    SyntheticSessionOptions options = SyntheticPreset("tiny");
    options.seed = 3;
    session_ = new SyntheticSession(GenerateSyntheticSession(options));
  }
  static void TearDownTestSuite() {
    delete session_;
    session_ = nullptr;
  }
  static SyntheticSession* session_;
};
SyntheticSession* TinySession::session_ = nullptr;

TEST_F(TinySession, CalibratesFromTheWrittenFolderWithinTheBars) {
  const std::filesystem::path temp = testing::TempDir();
  const std::filesystem::path dir = temp / "tiny";
  WriteSyntheticSession(*session_, dir);
  // The estimator must not see the truth: move it out of the folder first.
  std::filesystem::rename(dir / "truth", temp / "truth");
  RigCalibrationSummary summary;
  const Rig rig = CalibrateSession(dir, RigCalibrationOptions(), &summary);
  EXPECT_TRUE(summary.floor_used);
  EXPECT_EQ(summary.termination, "CONVERGENCE");

  const double sigma = session_->options.calibration.noise_px;
  const double two_n = 2.0 * summary.num_observations;
  const double dof = two_n - summary.num_free_parameters;
  const double expected_rms = sigma * std::sqrt(dof / two_n);
  EXPECT_NEAR(summary.rms_px / expected_rms, 1.0, 4.0 / std::sqrt(2.0 * dof));
  EXPECT_NEAR(summary.rms_px / expected_rms, 1.0, 0.1);  // the lead's bar

  // The small preset's bars are 2 mm, 0.1 deg and 0.2 % (met there: 1.7 mm, 0.05 deg, 0.02 % on
  // seed 7). Tiny has 6 cameras and a third of the views, so its principal points and rotations are
  // looser, and its single noisy floor view tilts the world by about 0.015 deg, which moves cameras
  // 4-5 m away by 1-2 mm: this seed measured 3.6 mm, 0.093 deg, 0.07 %.
  const Errors errors = Compare(session_->rig, rig);
  EXPECT_LT(errors.max_center_m, 0.005);
  EXPECT_LT(errors.max_rotation_deg, 0.2);
  EXPECT_LT(errors.max_focal_pct, 0.2);
  std::printf(
      "tiny: max centre %.3f mm, rotation %.4f deg, focal %.4f %%, rms %.4f px (expected %.4f)\n",
      1e3 * errors.max_center_m, errors.max_rotation_deg, errors.max_focal_pct, summary.rms_px,
      expected_rms);

  // What rig.toml would hold round-trips through the writer and reader.
  WriteRigToml(dir / "rig.toml", rig);
  const Rig read = ReadRigToml(dir / "rig.toml");
  EXPECT_TRUE(read.adjusted);
  EXPECT_NEAR(read.error_px, summary.rms_px, 1e-12);
  EXPECT_LT(Compare(rig, read).max_center_m, 1e-9);
}

// The bars of the small preset (the demo session), on the seed the lead measures: camera centres
// within 2 mm, rotations within 0.1 deg, focal lengths within 0.2 %, RMS within 10 % of what the
// injected noise allows. In memory: the session's corners go straight into CalibrateRig.
TEST(SmallSession, MeetsTheCalibrationBars) {
  SyntheticSessionOptions options = SyntheticPreset("small");
  options.seed = 7;
  const SyntheticSession session = GenerateSyntheticSession(options);
  std::vector<RigCalibrationInput> cameras;
  for (size_t c = 0; c < session.config.cameras.size(); ++c) {
    RigCalibrationInput& camera = cameras.emplace_back();
    camera.name = session.config.cameras[c];
    camera.width = session.config.image_size[0];
    camera.height = session.config.image_size[1];
    camera.calibration = session.calibration.corners[c];
    camera.floor = session.floor.corners[c];
  }
  RigCalibrationSummary summary;
  const Rig rig = CalibrateRig(*session.config.board, cameras, RigCalibrationOptions(), &summary);
  const double sigma = options.calibration.noise_px;
  const double two_n = 2.0 * summary.num_observations;
  const double expected_rms = sigma * std::sqrt((two_n - summary.num_free_parameters) / two_n);
  EXPECT_NEAR(summary.rms_px / expected_rms, 1.0, 0.1);
  const Errors errors = Compare(session.rig, rig);
  EXPECT_LT(errors.max_center_m, 0.002);
  EXPECT_LT(errors.max_rotation_deg, 0.1);
  EXPECT_LT(errors.max_focal_pct, 0.2);
  std::printf(
      "small: max centre %.3f mm, rotation %.4f deg, focal %.4f %%, rms %.4f px (expected %.4f), "
      "%.2f s\n",
      1e3 * errors.max_center_m, errors.max_rotation_deg, errors.max_focal_pct, summary.rms_px,
      expected_rms, summary.time_s);
}

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

const char* kBoard =
    "[board]\ntype = \"charuco\"\ncols = 8\nrows = 6\nsquare_m = 0.1\nmarker_m = 0.075\n";

TEST(CalibrateSessionInput, NeedsTheImageSize) {
  const std::filesystem::path dir = testing::TempDir();
  WriteText(dir / "session.toml",
            std::string("[session]\nrate_hz = 120.0\nframes = 10\ncameras = [\"a\", \"b\"]\n\n") +
                kBoard);
  try {
    CalibrateSession(dir, RigCalibrationOptions(), nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "session.toml").string());
    EXPECT_EQ(e.place(), "[session].image_size");
  }
}

TEST(CalibrateSessionInput, NeedsTwoCamerasAndTheirCornerFiles) {
  const std::filesystem::path dir = testing::TempDir();
  WriteText(dir / "session.toml", std::string("[session]\nrate_hz = 120.0\nframes = 10\n"
                                              "cameras = [\"a\"]\nimage_size = [640, 480]\n\n") +
                                      kBoard);
  EXPECT_THROW(CalibrateSession(dir, RigCalibrationOptions(), nullptr), InputError);
  WriteText(dir / "session.toml",
            std::string("[session]\nrate_hz = 120.0\nframes = 10\n"
                        "cameras = [\"a\", \"b\"]\nimage_size = [640, 480]\n\n") +
                kBoard);
  WriteText(dir / "calibration" / "a.corners.csv", "frame,corner_id,x,y\n");
  WriteText(dir / "calibration" / "b.corners.csv", "frame,corner_id,x,y\n0,1,10.0,20.0\n");
  try {
    CalibrateSession(dir, RigCalibrationOptions(), nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    // Camera a's file has no views: the message names the camera and its file.
    EXPECT_NE(std::string(e.what()).find("a.corners.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("camera a"), std::string::npos) << e.what();
  }
  EXPECT_THROW(CalibrateSession(dir / "nowhere", RigCalibrationOptions(), nullptr), InputError);
}

}  // namespace
}  // namespace hamilton
