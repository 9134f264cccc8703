// Chessboard detection: OpenCV's 26 real photos (../shared/data/images/chessboard-opencv) and
// rendered boards with exact truth (ids in the board's order, pixel-centre convention, inverted
// prints).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calib/detect/board_detector.h"
#include "tests/calib/detect_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

constexpr int kSquarePx = 80;
constexpr int kMarginPx = 60;

// Square (0, 0) black, white margin.
cv::Mat FlatChessboard(const BoardConfig& board) {
  cv::Mat flat(board.rows * kSquarePx + 2 * kMarginPx, board.cols * kSquarePx + 2 * kMarginPx,
               CV_8UC1, cv::Scalar(255));
  for (int r = 0; r < board.rows; ++r)
    for (int c = 0; c < board.cols; ++c)
      if ((r + c) % 2 == 0)
        flat(cv::Rect(kMarginPx + c * kSquarePx, kMarginPx + r * kSquarePx, kSquarePx, kSquarePx))
            .setTo(0);
  return flat;
}

Eigen::Vector2d FlatPixel(const BoardConfig& board, const Eigen::Vector3d& p) {
  return Eigen::Vector2d(p.x() / board.square_m * kSquarePx + kMarginPx - 0.5,
                         p.y() / board.square_m * kSquarePx + kMarginPx - 0.5);
}

// Flat-image quads turned by quarter turns, so that OpenCV starts its grid at different corners.
std::vector<cv::Point2f> Turned(std::vector<cv::Point2f> quad, int quarter_turns) {
  std::rotate(quad.begin(), quad.begin() + quarter_turns % 4, quad.end());
  return quad;
}

void MeasureRendered(const BoardConfig& board, bool invert, int num_views) {
  const cv::Mat flat = FlatChessboard(board);
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  const BoardDetector detector(board);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  double sum_sq = 0.0, worst = 0.0;
  int n = 0, view = 0;
  const auto quads = testing::TestQuads();
  for (int q = 0; q < num_views; ++q)
    for (const int turns : {0, 2}) {
      const auto& base = quads[q];
      const cv::Matx33d h = testing::HomographyTo(flat.size(), Turned(base, turns));
      cv::Mat image = testing::RenderWarped(flat, h, cv::Size(800, 600), 4, 0.7, 2.0, view++);
      if (invert) cv::bitwise_not(image, image);
      const BoardDetection detection = detector.Detect(image);
      ASSERT_EQ(detection.size(), board.NumCorners()) << "view " << view;
      EXPECT_EQ(detection.inverted, invert);
      for (int i = 0; i < detection.size(); ++i) {
        const Eigen::Vector2d e =
            detection.pixels[i] -
            testing::ApplyHomography(h, FlatPixel(board, corners[detection.corner_ids[i]]));
        sum += e;
        sum_sq += e.squaredNorm();
        worst = std::max(worst, e.norm());
        ++n;
      }
    }
  const Eigen::Vector2d mean = sum / n;
  std::printf("chessboard %dx%d%s: n=%d mean (%+.4f, %+.4f) px, rms %.4f px, max %.4f px\n",
              board.cols, board.rows, invert ? " inverted" : "", n, mean.x(), mean.y(),
              std::sqrt(sum_sq / n), worst);
  EXPECT_LT(worst, 0.3);  // a wrong order would put corners squares away
  EXPECT_LT(mean.norm(), 0.05);
  EXPECT_LT(std::sqrt(sum_sq / n), 0.1);
}

TEST(ChessboardDetector, RenderedBoardsInBoardOrderWithoutBias) {
  MeasureRendered(testing::OpenCvChessboard(), false, 6);
}

TEST(ChessboardDetector, FindsInvertedBoards) {
  // Each inverted view costs findChessboardCorners about 2.5 s on the normal image first: 2 views.
  MeasureRendered(testing::OpenCvChessboard(), true, 2);
}

TEST(ChessboardDetector, FindsAllInnerCornersInAll26Photos) {
  HAMILTON_REQUIRE_SHARED(dir, "images/chessboard-opencv");
  const BoardConfig board = testing::OpenCvChessboard();
  const BoardDetector detector(board);
  int photos = 0;
  for (const char* side : {"left", "right"})
    for (const std::filesystem::path& path : testing::OpenCvChessboardPhotos(dir, side)) {
      const std::string name = path.filename().string();
      const cv::Mat image = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
      ASSERT_FALSE(image.empty()) << name;
      const BoardDetection detection = detector.Detect(image);
      EXPECT_EQ(detection.size(), 54) << name;
      EXPECT_FALSE(detection.inverted) << name;
      ++photos;
    }
  EXPECT_EQ(photos, 26);
}

TEST(ChessboardDetector, FirstCornerMatchesOpenCvReferenceUpToOrder) {
  HAMILTON_REQUIRE_SHARED(dir, "images/chessboard-opencv/left01.jpg");
  const cv::Mat image = cv::imread(dir.string(), cv::IMREAD_GRAYSCALE);
  const BoardDetection detection = BoardDetector(testing::OpenCvChessboard()).Detect(image);
  ASSERT_EQ(detection.size(), 54);
  // opencv460_reference_results.json: corner 0 of left01 at (244.405, 94.137), in OpenCV's order,
  // which may start at another end of the grid: the point must be one of the four grid ends.
  const Eigen::Vector2d reference(244.4053192138672, 94.13685607910156);
  double nearest = 1e9;
  for (const int id : {0, 8, 45, 53})
    nearest = std::min(nearest, (detection.pixels[id] - reference).norm());
  EXPECT_LT(nearest, 0.1);
}

TEST(ChessboardDetector, EmptyWhenTheBoardIsNotThere) {
  const BoardDetector detector(testing::OpenCvChessboard());
  EXPECT_TRUE(detector.Detect(cv::Mat(480, 640, CV_8UC1, cv::Scalar(90))).empty());
}

}  // namespace
}  // namespace hamilton
