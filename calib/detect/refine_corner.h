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
// convention (pixel (u, v)'s centre at (u, v)). False when the result is not finite, lies outside
// the image, or moved farther than the window half-size from `start` (it ran off the saddle).
bool RefineSaddle(const cv::Mat& grey, const Eigen::Vector2d& start,
                  const SaddleRefineOptions& options, Eigen::Vector2d* refined);

}  // namespace hamilton
