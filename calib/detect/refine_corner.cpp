#include "calib/detect/refine_corner.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Dense>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace hamilton {

namespace {

bool InsideImage(const cv::Mat& image, const Eigen::Vector2d& p) {
  return p.x() >= -0.5 && p.y() >= -0.5 && p.x() <= image.cols - 0.5 && p.y() <= image.rows - 0.5;
}

// Bilinear sample of a CV_32FC1 image at (x, y), pixel-centre convention; false outside the
// pixel centres' hull.
bool SampleBilinear(const cv::Mat& image, double x, double y, double* value) {
  if (!(x >= 0.0 && y >= 0.0 && x <= image.cols - 1.0 && y <= image.rows - 1.0)) return false;
  const int x0 = std::min(static_cast<int>(x), image.cols - 2);
  const int y0 = std::min(static_cast<int>(y), image.rows - 2);
  const double fx = x - x0, fy = y - y0;
  const float* r0 = image.ptr<float>(y0) + x0;
  const float* r1 = image.ptr<float>(y0 + 1) + x0;
  *value = (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
  return true;
}

}  // namespace

bool RefineSaddle(const cv::Mat& grey, const Eigen::Vector2d& start,
                  const SaddleRefineOptions& options, Eigen::Vector2d* refined) {
  CheckArgument(grey.type() == CV_8UC1 || grey.type() == CV_32FC1,
                "RefineSaddle: needs an 8-bit or float grey image");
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
  if (!InsideImage(grey, result)) return false;
  if ((result - start).norm() > options.half_window_px) return false;
  *refined = result;
  return true;
}

bool FitSaddle(const cv::Mat& smoothed, const Eigen::Vector2d& start, const Eigen::Matrix2d& axes,
               const SaddleFitOptions& options, Eigen::Vector2d* refined) {
  CheckArgument(smoothed.type() == CV_32FC1, "FitSaddle: needs a float grey image");
  CheckArgument(options.half_samples >= 1, "FitSaddle: half_samples must be positive");
  if (!start.allFinite() || !axes.allFinite() || smoothed.cols < 2 || smoothed.rows < 2)
    return false;
  const int k = options.half_samples;
  const int n = (2 * k + 1) * (2 * k + 1);
  // The design matrix is the same at every estimate: monomials of the grid offsets.
  Eigen::MatrixXd design(n, 6);
  for (int j = -k, m = 0; j <= k; ++j)
    for (int i = -k; i <= k; ++i, ++m) design.row(m) << i * i, i * j, j * j, i, j, 1.0;
  const Eigen::MatrixXd solve = (design.transpose() * design).ldlt().solve(design.transpose());
  const double reach = k * (axes.col(0).norm() + axes.col(1).norm());
  Eigen::Vector2d p = start;
  Eigen::VectorXd samples(n);
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    for (int j = -k, m = 0; j <= k; ++j)
      for (int i = -k; i <= k; ++i, ++m) {
        const Eigen::Vector2d at = p + axes * Eigen::Vector2d(i, j);
        if (!SampleBilinear(smoothed, at.x(), at.y(), &samples[m])) return false;
      }
    const Eigen::Matrix<double, 6, 1> q = solve * samples;
    Eigen::Matrix2d hessian;
    hessian << 2 * q[0], q[1], q[1], 2 * q[2];
    if (!(hessian.determinant() < 0.0)) return false;  // not a saddle
    const Eigen::Vector2d grid_step = -hessian.inverse() * Eigen::Vector2d(q[3], q[4]);
    if (!grid_step.allFinite() || grid_step.cwiseAbs().maxCoeff() > k) return false;
    const Eigen::Vector2d step = axes * grid_step;
    p += step;
    if (step.norm() < options.epsilon_px) break;
  }
  if (!InsideImage(smoothed, p) || (p - start).norm() > reach) return false;
  *refined = p;
  return true;
}

}  // namespace hamilton
