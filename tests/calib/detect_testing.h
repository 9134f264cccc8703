#pragma once
// Rendered boards with exact truth for the detector tests: a flat board image warped by a known
// homography, supersampled and area-averaged (as a sensor integrates light), in the pixel-centre
// convention (pixel (u, v)'s centre at (u, v)); the boards of OpenCV's sample photos
// (../shared/data/images); a pinhole camera calibrated through rendered views.

#include <cstdio>
#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/camera_calibration.h"
#include "calib/detect/board_detector.h"
#include "core/board.h"

namespace hamilton::testing {

// OpenCV's sample chessboard (images/chessboard-opencv): 10 x 7 squares of 25 mm, 9 x 6 inner
// corners.
inline BoardConfig OpenCvChessboard() {
  BoardConfig board;
  board.type = BoardType::kChessboard;
  board.cols = 10;
  board.rows = 7;
  board.square_m = 0.025;
  return board;
}

// The 13 photos of one side ("left" or "right") of OpenCV's chessboard set in `dir`: <side>01.jpg
// to <side>14.jpg without <side>10.jpg, which is not in OpenCV's sample set.
inline std::vector<std::filesystem::path> OpenCvChessboardPhotos(const std::filesystem::path& dir,
                                                                 const char* side = "left") {
  std::vector<std::filesystem::path> images;
  for (int i = 1; i <= 14; ++i) {
    if (i == 10) continue;
    char name[32];
    std::snprintf(name, sizeof(name), "%s%02d.jpg", side, i);
    images.push_back(dir / name);
  }
  return images;
}

// A ChArUco board of `cols` x `rows` squares of side `square_m`, markers of side `marker_m`
// (metres), DICT_6X6_250.
inline BoardConfig MakeCharucoBoard(int cols, int rows, double square_m, double marker_m) {
  BoardConfig board;
  board.type = BoardType::kCharuco;
  board.cols = cols;
  board.rows = rows;
  board.square_m = square_m;
  board.marker_m = marker_m;
  board.dictionary = "DICT_6X6_250";
  return board;
}

// The board of OpenCV's ChArUco tutorial photos (images/charuco-opencv): 5 x 7 squares of 40 mm,
// 20 mm markers, DICT_6X6_250.
inline BoardConfig OpenCvCharucoTutorialBoard() { return MakeCharucoBoard(5, 7, 0.04, 0.02); }

// Maps a pixel through a homography.
inline Eigen::Vector2d ApplyHomography(const cv::Matx33d& h, const Eigen::Vector2d& p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x(), p.y(), 1.0);
  return Eigen::Vector2d(q[0] / q[2], q[1] / q[2]);
}

// The homography taking the flat image's four outer corners (the pixel edges: (-0.5, -0.5) ...)
// to `quad` (four output points, same order: top-left, top-right, bottom-right, bottom-left).
inline cv::Matx33d HomographyTo(const cv::Size& flat_size, const std::vector<cv::Point2f>& quad) {
  const float w = static_cast<float>(flat_size.width) - 0.5f;
  const float h = static_cast<float>(flat_size.height) - 0.5f;
  const std::vector<cv::Point2f> from{{-0.5f, -0.5f}, {w, -0.5f}, {w, h}, {-0.5f, h}};
  return cv::Matx33d(cv::getPerspectiveTransform(from, quad));
}

// `flat` warped by `flat_to_out` (flat pixel -> output pixel, both pixel-centre) into an image of
// `size`: rendered at `supersample` times the resolution with bilinear sampling, then averaged over
// each output pixel's area, then blurred by a Gaussian of `blur_sigma` output pixels and given
// Gaussian noise of `noise_sigma` grey levels (fixed seed).
inline cv::Mat RenderWarped(const cv::Mat& flat, const cv::Matx33d& flat_to_out, cv::Size size,
                            int supersample = 4, double blur_sigma = 0.7, double noise_sigma = 2.0,
                            uint64_t seed = 7) {
  const double f = supersample;
  // Output pixel x covers high-resolution pixels f x .. f x + f - 1, whose centres average
  // f x + (f - 1) / 2.
  const cv::Matx33d out_to_high(f, 0, (f - 1) / 2, 0, f, (f - 1) / 2, 0, 0, 1);
  cv::Mat high;
  cv::warpPerspective(flat, high, out_to_high * flat_to_out, size * supersample, cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(255));
  cv::Mat out;
  cv::resize(high, out, size, 0, 0, cv::INTER_AREA);
  if (blur_sigma > 0) cv::GaussianBlur(out, out, cv::Size(0, 0), blur_sigma);
  if (noise_sigma > 0) {
    cv::Mat noise(out.size(), CV_32F);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma);
    cv::Mat as_float;
    out.convertTo(as_float, CV_32F);
    as_float += noise;
    as_float.convertTo(out, CV_8U);
  }
  return out;
}

// Views for the rendered tests: quads in an 800 x 600 image, from frontal to strongly tilted.
inline std::vector<std::vector<cv::Point2f>> TestQuads() {
  return {
      {{150, 80}, {620, 95}, {610, 540}, {140, 520}},
      {{200, 120}, {560, 60}, {600, 500}, {170, 430}},
      {{100, 200}, {520, 100}, {700, 420}, {160, 560}},
      {{300, 50}, {700, 150}, {620, 580}, {80, 480}},
      {{120, 60}, {480, 140}, {470, 420}, {110, 540}},
      {{250, 150}, {450, 140}, {470, 330}, {240, 340}},
  };
}

// A pinhole camera without distortion looking at a board from eight poses: per pose the homography
// from the flat image to an 800 x 600 image. `flat_to_board` maps flat pixels to board metres (z =
// 0); the board's centre (metres) is put near the optical axis, 0.45 to 0.6 m away.
inline std::vector<cv::Matx33d> CameraViews(const cv::Matx33d& K, const cv::Matx33d& flat_to_board,
                                            const cv::Point2d& board_centre) {
  const double tilts[8][3] = {{0.35, 0.0, 0.0},   {-0.35, 0.1, 0.2}, {0.0, 0.4, -0.1},
                              {0.1, -0.4, 0.3},   {0.3, 0.3, 1.2},   {-0.25, -0.3, -0.8},
                              {0.45, -0.15, 2.0}, {-0.1, 0.45, -2.5}};
  std::vector<cv::Matx33d> views;
  for (int i = 0; i < 8; ++i) {
    cv::Matx33d R;
    cv::Rodrigues(cv::Vec3d(tilts[i][0], tilts[i][1], tilts[i][2]), R);
    const cv::Vec3d offset(0.02 * (i % 3 - 1), 0.015 * (i % 2 ? 1 : -1), 0.45 + 0.02 * i);
    const cv::Vec3d t = offset - R * cv::Vec3d(board_centre.x, board_centre.y, 0.0);
    const cv::Matx33d board_to_image =
        K * cv::Matx33d(R(0, 0), R(0, 1), t[0], R(1, 0), R(1, 1), t[1], R(2, 0), R(2, 1), t[2]);
    views.push_back(board_to_image * flat_to_board);
  }
  return views;
}

struct RenderedCalibration {
  Camera camera;
  CameraIntrinsicsSummary summary;
  std::vector<int> corners_per_view;  // corners detected in each of the eight views
};

// Detection through calibration: `flat` (a flat image of `board`, see CameraViews for
// `flat_to_board` and `board_centre`) rendered through the eight CameraViews of the pinhole
// camera fx 700, fy 705, cx 402.3, cy 297.8 (view i with noise seed i), detected as `board`, and
// an 800 x 600 camera without distortion calibrated from all eight views; the camera is printed as
// "rendered <what> camera".
inline RenderedCalibration CalibrateRenderedCamera(const BoardConfig& board, const cv::Mat& flat,
                                                   const cv::Matx33d& flat_to_board,
                                                   const cv::Point2d& board_centre,
                                                   const char* what) {
  const cv::Matx33d K(700, 0, 402.3, 0, 705, 297.8, 0, 0, 1);
  const BoardDetector detector(board);
  RenderedCalibration result;
  std::vector<BoardView> views;
  int frame = 0;
  for (const cv::Matx33d& h : CameraViews(K, flat_to_board, board_centre)) {
    const cv::Mat image = RenderWarped(flat, h, cv::Size(800, 600), 4, 0.7, 2.0, frame);
    const BoardDetection detection = detector.Detect(image);
    result.corners_per_view.push_back(detection.size());
    views.push_back(MakeDetectionView(detection, board, frame++, "rendered"));
  }
  CameraIntrinsicsOptions options;
  options.num_distortion = 0;
  result.camera = CalibrateCameraFromViews(views, 800, 600, "rendered", options, &result.summary);
  std::printf("rendered %s camera: fx %.3f fy %.3f cx %.3f cy %.3f, rms %.4f px\n", what,
              result.camera.fx(), result.camera.fy(), result.camera.cx(), result.camera.cy(),
              result.summary.rms_px);
  return result;
}

}  // namespace hamilton::testing
