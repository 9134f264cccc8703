#include "calib/detect/refine_corner.h"

#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace hamilton {

bool RefineSaddle(const cv::Mat& grey, const Eigen::Vector2d& start,
                  const SaddleRefineOptions& options, Eigen::Vector2d* refined) {
  CheckArgument(grey.type() == CV_8UC1, "RefineSaddle: needs an 8-bit grey image");
  CheckArgument(options.half_window_px >= 1, "RefineSaddle: half_window_px must be positive");
  if (!start.allFinite()) return false;
  std::vector<cv::Point2f> corner{
      cv::Point2f(static_cast<float>(start.x()), static_cast<float>(start.y()))};
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
                                  options.max_iterations, options.epsilon_px);
  cv::cornerSubPix(grey, corner, cv::Size(options.half_window_px, options.half_window_px),
                   cv::Size(-1, -1), criteria);
  const Eigen::Vector2d result(corner[0].x, corner[0].y);
  if (!result.allFinite()) return false;
  if (result.x() < -0.5 || result.y() < -0.5 || result.x() > grey.cols - 0.5 ||
      result.y() > grey.rows - 0.5)
    return false;
  if ((result - start).norm() > options.half_window_px) return false;
  *refined = result;
  return true;
}

}  // namespace hamilton
