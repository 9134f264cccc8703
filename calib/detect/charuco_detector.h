#pragma once
// ChArUco boards with OpenCV 4.6's aruco module: ArUco markers (cv::aruco::detectMarkers, then
// refineDetectedMarkers against the board), chessboard corners interpolated between them
// (cv::aruco::interpolateCornersCharuco, local homographies), and our own sub-pixel refinement of
// every corner.
//
// Why our own refinement: OpenCV 4.6's interpolateCornersCharuco returns corners shifted by about
// +0.5 px in x and y against the pixel-centre convention (opencv issue #25539; measured here on
// rendered boards with exact truth: mean error (+0.49, +0.49) px) and can misplace single corners
// (opencv_contrib issue #3301). Each corner is therefore refined again from the interpolated
// position: by default as the saddle point of a quadratic surface fitted to the lightly smoothed
// image over a small window that follows the board's squares (refine_corner.h FitSaddle; its
// reach is a fraction of the white margin between the corner and the nearest marker, so the
// markers' bits stay out), or with cv::cornerSubPix (kCornerSubPix, the earlier refinement). A
// corner that lands farther than max_shift from where the adjacent markers' homography puts it is
// refined once more from that prediction, and dropped if it still disagrees. On rendered truth the
// mean error is below 0.01 px and the RMS 0.02-0.05 px from 100 px down to 12 px squares
// (tests/calib/detect_charuco_test.cpp, bench/charuco_corner_bench.cpp, docs/board_detection.md).

#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "calib/detect/board_detection.h"
#include "core/board.h"

namespace hamilton {

// How each interpolated corner is refined (calib/detect/refine_corner.h).
enum class CornerRefinement {
  kCornerSubPix,  // cv::cornerSubPix (RefineSaddle) everywhere
  kSaddleFit,     // the saddle point of a quadratic surface (FitSaddle) everywhere
  // kSaddleFit where cornerSubPix's half-window would be below saddle_below_window_px (small or
  // oblique squares), kCornerSubPix elsewhere (its wide window averages more image noise), checked
  // by the saddle fit: where the two disagree by more than auto_max_disagreement_px, the saddle
  // fit's corner is kept (cornerSubPix's rare outliers; see docs/board_detection.md).
  kAuto,
};

struct CharucoDetectorOptions {
  // Recover markers the first pass missed with cv::aruco::refineDetectedMarkers and the board.
  bool refine_markers = true;
  // A corner is interpolated from at least this many adjacent markers (1 or 2; OpenCV's
  // minMarkers).
  int min_markers = 2;
  CornerRefinement refinement = CornerRefinement::kAuto;
  int saddle_below_window_px = 5;
  double auto_max_disagreement_px = 0.5;
  // The saddle fit reads the image smoothed by a Gaussian of this sigma, pixels (0: unsmoothed);
  // cornerSubPix reads it as it is.
  double smoothing_sigma_px = 0.7;
  // kCornerSubPix window half-size: window_ratio times the corner's margin (the distance in
  // pixels, along one square side, between the corner and the nearest marker corner), clamped to
  // [min_window_px, max_window_px]. Below 1 keeps marker edges out of the window.
  double window_ratio = 0.8;
  int min_window_px = 2;
  int max_window_px = 15;
  // kSaddleFit: the window spans +-saddle_reach_ratio x the margin (pixels) along each of the
  // board's two directions through the corner (a parallelogram in the image), at most
  // +-saddle_max_reach_px along each, sampled at most 1 px apart (at least 5 x 5 samples).
  // Measured best in bench/charuco_corner_bench.cpp: larger reaches let the markers' borders
  // weaken the saddle and the fit becomes noise-sensitive on small squares.
  double saddle_reach_ratio = 0.6;
  double saddle_max_reach_px = 4.0;
  int max_iterations = 50;
  double epsilon_px = 1e-3;  // the refinement stops when a step moves less than this
  // A refined corner may lie at most max(max_shift_ratio * margin, min_shift_px) pixels from the
  // position the adjacent markers' homography predicts.
  double max_shift_ratio = 0.5;
  double min_shift_px = 1.5;

  std::string Check() const;
};

class CharucoDetector {
 public:
  // Throws std::invalid_argument when the board is not a valid charuco board, the dictionary is
  // unknown or too small for the board's markers, or the options are invalid.
  CharucoDetector(const BoardConfig& board, const CharucoDetectorOptions& options = {});
  ~CharucoDetector();

  // Corners (ids as core/board.h numbers them) and markers in an 8-bit grey image.
  BoardDetection Detect(const cv::Mat& grey) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hamilton
