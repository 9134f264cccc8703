// Single-camera calibration from images and video: OpenCV's real chessboard and ChArUco photos
// against OpenCV's own results (../shared/data/images), and bad input.
#include <sys/wait.h>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "calib/camera_calibration.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "tests/calib/detect_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// opencv460_reference_results.json, "left" / "flags0": cv::calibrateCamera on the 13 left photos
// with cornerSubPix windows of half-size 11.
constexpr double kLeftFx = 536.0742564017249, kLeftFy = 536.017168423211;
constexpr double kLeftCx = 342.3700030517329, kLeftCy = 235.53759239656185;
constexpr double kLeftOpenCvRms = 0.4087781719054728;
// tutorial_camera_charuco.yml (img_00..img_03, OpenCV's own corners).
constexpr double kCharucoFx = 452.51072219637672, kCharucoFy = 456.76707935146891;
constexpr double kCharucoCx = 317.70297317353277, kCharucoCy = 277.75155919135995;

using testing::OpenCvChessboard;
using testing::OpenCvChessboardPhotos;

double Percent(double value, double reference) { return 100.0 * (value - reference) / reference; }

void PrintCamera(const char* what, const Camera& camera, const CameraIntrinsicsSummary& summary) {
  std::printf(
      "%s: fx %.3f fy %.3f cx %.3f cy %.3f, rms %.4f px (OpenCV convention %.4f px), "
      "%d views\n",
      what, camera.fx(), camera.fy(), camera.cx(), camera.cy(), summary.rms_px,
      summary.opencv_rms_px, summary.num_used);
}

// The 13 left photos in `dir` calibrated with cornerSubPix half-windows of
// `fixed_half_window_px` (0: the default windows), printed as `what`.
Camera CalibrateLeftPhotos(const fs::path& dir, int fixed_half_window_px, const char* what,
                           CameraIntrinsicsSummary* summary) {
  CameraIntrinsicsOptions options;
  options.detector.chessboard.fixed_half_window_px = fixed_half_window_px;
  const Camera camera =
      CalibrateCameraFromImages(OpenCvChessboard(), OpenCvChessboardPhotos(dir), options, summary);
  PrintCamera(what, camera, *summary);
  return camera;
}

TEST(CameraCalibration, ReproducesOpenCvOnTheLeftChessboardPhotos) {
  HAMILTON_REQUIRE_SHARED(dir, "images/chessboard-opencv/left01.jpg");
  // The reference's corner settings: cornerSubPix half-window 11 everywhere.
  CameraIntrinsicsSummary summary;
  const Camera camera =
      CalibrateLeftPhotos(dir.parent_path(), 11, "left, OpenCV's settings", &summary);
  EXPECT_EQ(summary.num_frames, 13);
  EXPECT_EQ(summary.num_used, 13);
  EXPECT_EQ(summary.num_corners, 13 * 54);
  EXPECT_LT(std::abs(Percent(camera.fx(), kLeftFx)), 0.5);
  EXPECT_LT(std::abs(Percent(camera.fy(), kLeftFy)), 0.5);
  EXPECT_LT(std::abs(camera.cx() - kLeftCx), 2.0);
  EXPECT_LT(std::abs(camera.cy() - kLeftCy), 2.0);
  EXPECT_NEAR(summary.opencv_rms_px, kLeftOpenCvRms, 0.01);
  EXPECT_NEAR(summary.rms_px, summary.opencv_rms_px / std::sqrt(2.0), 1e-6);  // float pixels
}

// The default windows (0.4 of the corner spacing) against OpenCV's fixed 11 px. OpenCV's printed
// board has its outer squares cut by the paper's edge, and in the smaller views an 11 px window
// reaches that edge: on rendered copies of the board with known truth that biases fx and fy by
// +0.5 %, while the default and fixed 5-7 px windows stay within 0.03 % of the truth
// (bench/chessboard_window_bench.cpp, docs/board_detection.md). So on the real photos the default
// must agree with a 7 px window, which never reaches the edge, to well under the 0.5 % the edge
// costs (0.1 %: the windows' spread against truth is 0.03 %), fit better than OpenCV's corners,
// and keep the principal point within 2 px of OpenCV's.
TEST(CameraCalibration, DefaultCornersAreTheUnbiasedOnesOnTheLeftPhotos) {
  HAMILTON_REQUIRE_SHARED(dir, "images/chessboard-opencv/left01.jpg");
  CameraIntrinsicsSummary summary;
  const Camera camera = CalibrateLeftPhotos(dir.parent_path(), 0, "left, defaults", &summary);
  std::printf("  against OpenCV: fx %+.3f %%, fy %+.3f %%, cx %+.3f px, cy %+.3f px\n",
              Percent(camera.fx(), kLeftFx), Percent(camera.fy(), kLeftFy), camera.cx() - kLeftCx,
              camera.cy() - kLeftCy);
  CameraIntrinsicsSummary seven_summary;
  const Camera reference =
      CalibrateLeftPhotos(dir.parent_path(), 7, "left, half-window 7", &seven_summary);
  EXPECT_LT(std::abs(Percent(camera.fx(), reference.fx())), 0.1);
  EXPECT_LT(std::abs(Percent(camera.fy(), reference.fy())), 0.1);
  EXPECT_EQ(summary.num_used, 13);
  EXPECT_LT(summary.opencv_rms_px, 0.5 * kLeftOpenCvRms);
  EXPECT_LT(std::abs(camera.cx() - kLeftCx), 2.0);
  EXPECT_LT(std::abs(camera.cy() - kLeftCy), 2.0);
  ASSERT_EQ(summary.views.size(), 13u);
  for (const CalibrationViewSummary& view : summary.views) {
    EXPECT_TRUE(view.used) << view.source;
    EXPECT_GT(view.rms_px, 0.0) << view.source;
    EXPECT_LT(view.rms_px, 0.3) << view.source;
  }
}

TEST(CameraCalibration, AgreesWithOpenCvsTutorialOnTheCharucoPhotos) {
  HAMILTON_REQUIRE_SHARED(dir, "images/charuco-opencv/img_00.jpg");
  const BoardConfig board = testing::OpenCvCharucoTutorialBoard();
  std::vector<fs::path> images;
  for (const char* name : {"img_00.jpg", "img_01.jpg", "img_02.jpg", "img_03.jpg"})
    images.push_back(dir.parent_path() / name);
  CameraIntrinsicsSummary summary;
  const Camera camera = CalibrateCameraFromImages(board, images, {}, &summary);
  PrintCamera("charuco", camera, summary);
  EXPECT_EQ(summary.num_used, 4);
  EXPECT_LT(std::abs(Percent(camera.fx(), kCharucoFx)), 2.0);
  EXPECT_LT(std::abs(Percent(camera.fy(), kCharucoFy)), 2.0);
  EXPECT_LT(std::abs(Percent(camera.cx(), kCharucoCx)), 2.0);
  EXPECT_LT(std::abs(Percent(camera.cy(), kCharucoCy)), 2.0);
}

TEST(CameraCalibration, VideoOfThePhotosGivesTheSameCamera) {
  HAMILTON_REQUIRE_SHARED(dir, "images/chessboard-opencv/left01.jpg");
  const fs::path video = testing::TempDir() / "left.avi";
  {
    cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0,
                           cv::Size(640, 480), true);
    if (!writer.isOpened()) GTEST_SKIP() << "no MJPG video writer in this OpenCV build";
    for (const fs::path& image : OpenCvChessboardPhotos(dir.parent_path())) {
      const cv::Mat frame = cv::imread(image.string(), cv::IMREAD_COLOR);
      writer.write(frame);
      writer.write(cv::Mat(480, 640, CV_8UC3, cv::Scalar(128, 128, 128)));  // no board
    }
  }
  CameraIntrinsicsSummary from_images, from_video;
  const Camera reference = CalibrateCameraFromImages(
      OpenCvChessboard(), OpenCvChessboardPhotos(dir.parent_path()), {}, &from_images);
  const Camera camera = CalibrateCameraFromVideo(OpenCvChessboard(), video, {}, &from_video);
  PrintCamera("video", camera, from_video);
  EXPECT_EQ(from_video.num_frames, 26);
  EXPECT_EQ(from_video.num_detected, 13);
  EXPECT_EQ(from_video.views[2].frame, 2);
  EXPECT_LT(std::abs(Percent(camera.fx(), reference.fx())), 0.3);
  EXPECT_LT(std::abs(camera.cx() - reference.cx()), 1.0);
  // Every second frame.
  CameraIntrinsicsOptions options;
  options.video_stride = 2;
  CalibrateCameraFromVideo(OpenCvChessboard(), video, options, &from_video);
  EXPECT_EQ(from_video.num_frames, 13);
  EXPECT_EQ(from_video.num_detected, 13);
}

// Runs `call`, expecting an InputError whose message names `file`.
template <typename F>
void ExpectInputErrorNaming(F call, const std::string& file) {
  try {
    call();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

TEST(CameraCalibration, BadInputNamesTheFile) {
  const fs::path dir = testing::TempDir();
  const fs::path garbage = dir / "garbage.jpg";
  std::ofstream(garbage) << "not a jpeg";
  const fs::path blank = dir / "blank.png";
  cv::imwrite(blank.string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(200)));
  const fs::path small = dir / "small.png";
  cv::imwrite(small.string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(200)));
  CameraIntrinsicsSummary summary;
  ExpectInputErrorNaming(
      [&] {
        CalibrateCameraFromImages(OpenCvChessboard(), {blank, garbage}, {}, &summary);
      },
      "garbage.jpg");
  ExpectInputErrorNaming(
      [&] { CalibrateCameraFromImages(OpenCvChessboard(), {dir / "missing.png"}, {}, &summary); },
      "missing.png");
  ExpectInputErrorNaming(
      [&] {
        CalibrateCameraFromImages(OpenCvChessboard(), {blank, blank}, {}, &summary);
      },
      "blank.png");
  ExpectInputErrorNaming(
      [&] {
        CalibrateCameraFromImages(OpenCvChessboard(), {blank, small}, {}, &summary);
      },
      "small.png");
  ExpectInputErrorNaming(
      [&] { CalibrateCameraFromVideo(OpenCvChessboard(), garbage, {}, &summary); }, "garbage.jpg");
  // A corner that is not a number.
  BoardView view;
  view.corner_ids = {0, 1, 2, 3};
  view.points_in_board.assign(4, Eigen::Vector3d::Zero());
  view.pixels.assign(4, Eigen::Vector2d(1.0, std::nan("")));
  ExpectInputErrorNaming(
      [&] { CalibrateCameraFromViews({view}, 640, 480, "corners.csv", {}, &summary); },
      "corners.csv");
  BoardDetection detection;
  detection.corner_ids = {5};
  detection.pixels = {Eigen::Vector2d(std::nan(""), 3.0)};
  ExpectInputErrorNaming([&] { MakeDetectionView(detection, OpenCvChessboard(), 7, "take.mp4"); },
                         "take.mp4");
}

TEST(CameraCalibration, TooFewViewsIsAnInputError) {
  HAMILTON_REQUIRE_SHARED(dir, "images/chessboard-opencv/left01.jpg");
  CameraIntrinsicsSummary summary;
  ExpectInputErrorNaming(
      [&] {
        CalibrateCameraFromImages(OpenCvChessboard(), {dir, dir.parent_path() / "left02.jpg"}, {},
                                  &summary);
      },
      "left01.jpg");
  EXPECT_EQ(summary.num_detected, 2);
}

// The `hamilton calibrate-camera` program, when it is built: a rig.toml on success, exit status 2
// naming the file on bad input.
TEST(CameraCalibration, CommandWritesARigOrExitsWith2) {
  HAMILTON_REQUIRE_SHARED(dir, "images/chessboard-opencv/left01.jpg");
  const fs::path program = fs::path(HAMILTON_BINARY_DIR) / "app" / "hamilton";
  if (!fs::exists(program)) GTEST_SKIP() << "build the hamilton target first";
  const fs::path tmp = testing::TempDir();
  std::ofstream(tmp / "board.toml") << "[board]\ntype = \"chessboard\"\ncols = 10\nrows = 7\n"
                                       "square_m = 0.025\nmarker_m = 0.0\n";
  std::string command = program.string() + " calibrate-camera --board " +
                        (tmp / "board.toml").string() + " --out " + (tmp / "rig.toml").string();
  for (const fs::path& image : OpenCvChessboardPhotos(dir.parent_path()))
    command += " " + image.string();
  const std::string quiet = " > " + (tmp / "out.txt").string() + " 2>&1";
  ASSERT_EQ(std::system((command + quiet).c_str()), 0);
  const Rig rig = ReadRigToml(tmp / "rig.toml");
  ASSERT_EQ(rig.cameras.size(), 1u);
  EXPECT_EQ(rig.cameras[0].width, 640);
  EXPECT_NEAR(rig.cameras[0].fx(), 533.3, 1.0);
  EXPECT_GT(rig.error_px, 0.0);
  std::ofstream(tmp / "bad.jpg") << "garbage";
  const int status = std::system(
      (program.string() + " calibrate-camera --board " + (tmp / "board.toml").string() + " --out " +
       (tmp / "rig2.toml").string() + " " + (tmp / "bad.jpg").string() + quiet)
          .c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  std::ifstream out(tmp / "out.txt");
  const std::string message((std::istreambuf_iterator<char>(out)),
                            std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("bad.jpg"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(tmp / "rig2.toml"));
}

}  // namespace
}  // namespace hamilton
