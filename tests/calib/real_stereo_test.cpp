// CalibrateRig on real photographs: OpenCV's 13 stereo pairs of a 9 x 6 inner-corner chessboard
// (25 mm squares, ../shared/data/images/chessboard-opencv), corners found by
// cv::findChessboardCorners + cv::cornerSubPix as the reference results were made, compared with
// OpenCV 4.6's own calibrateCamera and stereoCalibrate on the same images. No floor view: the left
// camera is the world frame.

#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/calibrate_rig.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// The 9 x 6 inner corners of one image, in OpenCV's row-major order (id = row * 9 + col, as
// core/board.h numbers a chessboard's corners); no corners when the board is not found.
std::vector<CornerObservation> DetectCorners(const std::filesystem::path& path) {
  const cv::Mat image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  std::vector<cv::Point2f> corners;
  if (image.empty() || !cv::findChessboardCorners(image, cv::Size(9, 6), corners)) return {};
  cv::cornerSubPix(image, corners, cv::Size(11, 11), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 1e-6));
  std::vector<CornerObservation> observations;
  for (size_t i = 0; i < corners.size(); ++i)
    observations.push_back({static_cast<int>(i), Eigen::Vector2d(corners[i].x, corners[i].y)});
  return observations;
}

class RealStereo : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::filesystem::path json =
        testing::SharedData("images/chessboard-opencv/opencv460_reference_results.json");
    if (json.empty() || !std::filesystem::exists(json))
      GTEST_SKIP() << "needs ../shared/data/images/chessboard-opencv (absent on this machine)";
    reference_ = nlohmann::json::parse(std::ifstream(json));
    board_.type = BoardType::kChessboard;
    board_.cols = 10;
    board_.rows = 7;
    board_.square_m = 0.025;
    board_.marker_m = 0.0;
    cameras_.resize(2);
    for (int c = 0; c < 2; ++c) {
      cameras_[c].name = kSides[c];
      cameras_[c].width = 640;
      cameras_[c].height = 480;
      for (const auto& name : reference_["_meta"]["images"]) {
        std::string file = name.get<std::string>();
        if (c == 1) file.replace(0, 4, "right");
        cameras_[c].calibration.frames.push_back(DetectCorners(json.parent_path() / file));
      }
    }
  }

  static constexpr const char* kSides[] = {"left", "right"};
  nlohmann::json reference_;
  BoardConfig board_;
  std::vector<RigCalibrationInput> cameras_;
};

// With every corner kept, the joint adjustment fits the corners as well as OpenCV's
// stereoCalibrate (its RMS is per corner, ours per component: sqrt(2) apart).
TEST_F(RealStereo, KeepingEveryCornerFitsLikeStereoCalibrate) {
  RigCalibrationOptions options;
  options.outlier_sigmas = 0.0;
  RigCalibrationSummary summary;
  const Rig rig = CalibrateRig(board_, cameras_, options, &summary);
  EXPECT_EQ(summary.num_observations, 2 * 13 * 54);
  EXPECT_NEAR(summary.rms_px * std::sqrt(2.0), reference_["stereo_joint"]["rms"].get<double>(),
              0.03);
  EXPECT_NEAR(rig.cameras[1].cam_from_world.translation.norm(),
              reference_["stereo_joint"]["baseline_m"].get<double>(), 0.001);
}

// The default rejects a few misdetected corners (up to 5.6 px off, most in the second pair) and
// agrees with OpenCV's intrinsics and baseline: focal lengths within 1 % (OpenCV calibrates each
// camera alone, with its own board poses; the joint fit shares them), principal points within
// 2.5 px, baseline within 1 mm of stereoCalibrate's 83.45 mm.
TEST_F(RealStereo, AgreesWithOpenCvAfterRejectingMisdetectedCorners) {
  RigCalibrationSummary summary;
  const Rig rig = CalibrateRig(board_, cameras_, RigCalibrationOptions(), &summary);
  EXPECT_FALSE(summary.floor_used);
  for (int c = 0; c < 2; ++c) {
    const nlohmann::json& cv = reference_[kSides[c]]["flags0"];
    const Camera& camera = rig.cameras[c];
    EXPECT_NEAR(camera.fx() / cv["fx"].get<double>(), 1.0, 0.01) << kSides[c];
    EXPECT_NEAR(camera.fy() / cv["fy"].get<double>(), 1.0, 0.01) << kSides[c];
    EXPECT_NEAR(camera.cx(), cv["cx"].get<double>(), 2.5) << kSides[c];
    EXPECT_NEAR(camera.cy(), cv["cy"].get<double>(), 2.5) << kSides[c];
  }
  const int outliers = summary.cameras[0].num_outliers + summary.cameras[1].num_outliers;
  EXPECT_LT(outliers, 0.03 * 2 * 13 * 54);
  EXPECT_LT(summary.rms_px * std::sqrt(2.0), 0.3);
  const double baseline = rig.cameras[1].cam_from_world.translation.norm();
  EXPECT_NEAR(baseline, reference_["stereo_joint"]["baseline_m"].get<double>(), 0.001);
  std::printf("left fx %.2f, right fx %.2f, baseline %.2f mm, rms %.3f px, %d outliers\n",
              rig.cameras[0].fx(), rig.cameras[1].fx(), 1e3 * baseline, summary.rms_px, outliers);
}

}  // namespace
}  // namespace hamilton
