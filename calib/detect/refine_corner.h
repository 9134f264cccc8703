#pragma once
// Sub-pixel refinement of one chessboard saddle (the meeting point of two black and two white
// squares), shared by the ChArUco and chessboard detectors.

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace hamilton {

struct SaddleRefineOptions {
  // cv::cornerSubPix's window half-size, pixels: the window is (2 w + 1) pixels wide. It must stay
  // clear of other edges (markers, neighbouring corners) yet hold enough of the two edges through
  // the saddle.
  int half_window_px = 5;
  int max_iterations = 50;
  double epsilon_px = 1e-3;  // stop when an iteration moves less than this
};

// Refines `start` to the saddle nearby with cv::cornerSubPix, which works in the pixel-centre
// convention (pixel (u, v)'s centre at (u, v)). `grey` is CV_8UC1 or CV_32FC1. False when the
// result is not finite, lies outside the image, or moved farther than the window half-size from
// `start` (it ran off the saddle).
bool RefineSaddle(const cv::Mat& grey, const Eigen::Vector2d& start,
                  const SaddleRefineOptions& options, Eigen::Vector2d* refined);

struct SaddleFitOptions {
  // The quadratic is fitted to (2 k + 1)^2 samples, k = half_samples, on a grid of `axes` steps.
  int half_samples = 2;
  int max_iterations = 10;
  double epsilon_px = 1e-3;  // stop when a step moves less than this
};

// Refines `start` to the saddle point of the quadratic surface a i^2 + b i j + c j^2 + d i + e j +
// f fitted by least squares to `smoothed` (CV_32FC1, already smoothed) sampled bilinearly at p +
// axes * (i, j), i, j in -k..k, around the current estimate p, which moves to the fitted saddle
// until a step is below epsilon. `axes` holds the image offsets (pixels) of one grid step in its
// columns: the identity for an image-aligned window, or the board's two directions for a window
// that follows the board's squares (a parallelogram under perspective). A chessboard corner's
// neighbourhood is even under the half turn about the corner, so the fit's linear terms vanish
// there whatever the higher orders: unbiased for any window that sees only point-symmetric
// structure (the squares and, on a ChArUco board, the markers' black borders, not their bits).
// Pixel-centre convention. False when the fit is no saddle, a step leaves the window, a sample
// leaves the image, or the result lies farther than the window's reach from `start`.
bool FitSaddle(const cv::Mat& smoothed, const Eigen::Vector2d& start, const Eigen::Matrix2d& axes,
               const SaddleFitOptions& options, Eigen::Vector2d* refined);

}  // namespace hamilton
