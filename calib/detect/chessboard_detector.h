#pragma once
// Plain chessboards with OpenCV's calib3d: cv::findChessboardCorners (adaptive threshold,
// normalised image) and cv::cornerSubPix; when that finds nothing, the same on the inverted image
// (a board printed white on black: findChessboardCorners needs a light surround); optionally then
// cv::findChessboardCornersSB (sector based; about 1.5 s an 800 x 600 frame even when there is no
// board, so off by default; its grid is ordered as a normal print's). The whole inner-corner grid
// is found or nothing is.
//
// Board frame and ids as core/board.h: a board of cols x rows squares has (cols-1) x (rows-1) inner
// corners, id = r * (cols-1) + c. The square at the board origin (column 0, row 0) is black, as on
// OpenCV's ChArUco boards and its pattern generator. OpenCV returns the grid in an order of its own
// choosing; it is brought to the board's: x then y turn clockwise in the image (the printed face
// seen from the front, y down) and, when the board's colouring tells the two apart (cols + rows
// odd), corner 0 is the one whose outer square is black (white on an inverted print). A board with
// cols + rows even is symmetric under a half turn: its corner 0 may be either end (harmless for one
// camera's intrinsics).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "calib/detect/board_detection.h"
#include "core/board.h"

namespace hamilton {

struct ChessboardDetectorOptions {
  // Try the inverted image when the normal one shows no board (BoardDetector sets it from
  // BoardDetectorOptions::try_inverted).
  bool try_inverted = true;
  // Try cv::findChessboardCornersSB (sector based) when cv::findChessboardCorners fails on both
  // polarities (slow: see above).
  bool fallback_sector_based = false;
  // cornerSubPix window half-size: window_ratio times the smallest distance between neighbouring
  // corners, clamped to [2, max_half_window_px]; or, when fixed_half_window_px > 0, that many
  // pixels in every view (OpenCV's samples and tutorials use 11). The adaptive window is the
  // default because it is the accurate one: on rendered views of OpenCV's own printed board, whose
  // outer squares the paper's edge cuts, a fixed 11 px window reaches that edge in the smaller
  // views and biases fx by +0.5 % against truth, the ratio 0.4 by +0.03 %
  // (bench/chessboard_window_bench.cpp; docs/board_detection.md).
  double window_ratio = 0.4;
  int max_half_window_px = 11;
  int fixed_half_window_px = 0;
  int max_iterations = 30;
  double epsilon_px = 1e-6;

  std::string Check() const;
};

class ChessboardDetector {
 public:
  // Throws std::invalid_argument when the board is not a valid chessboard or the options are bad.
  ChessboardDetector(const BoardConfig& board, const ChessboardDetectorOptions& options = {});

  // Handles both print polarities itself (see try_inverted).
  BoardDetection Detect(const cv::Mat& grey) const;

 private:
  // cv::findChessboardCorners + cornerSubPix in OpenCV's order; empty when not found.
  std::vector<cv::Point2f> FindClassic(const cv::Mat& grey) const;

  BoardConfig board_;
  ChessboardDetectorOptions options_;
};

}  // namespace hamilton
