#include "synthetic/render/raster.h"

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

namespace hamilton {

Eigen::Vector2d PixelEllipse::HalfExtent() const {
  return Eigen::Vector2d(shape.row(0).norm(), shape.row(1).norm());
}

double PixelEllipse::MeanRadius() const { return std::sqrt(std::abs(shape.determinant())); }

cv::Rect EllipseBox(const PixelEllipse& ellipse, double margin) {
  const Eigen::Vector2d half = ellipse.HalfExtent().array() + margin;
  const int x0 = static_cast<int>(std::floor(ellipse.center.x() - half.x()));
  const int y0 = static_cast<int>(std::floor(ellipse.center.y() - half.y()));
  const int x1 = static_cast<int>(std::ceil(ellipse.center.x() + half.x())) + 1;
  const int y1 = static_cast<int>(std::ceil(ellipse.center.y() + half.y())) + 1;
  return cv::Rect(x0, y0, x1 - x0, y1 - y0);
}

void EllipseCoverage(const PixelEllipse& ellipse, cv::Point origin, int supersample,
                     cv::Mat* patch) {
  const Eigen::Matrix2d inv = ellipse.shape.inverse();
  // Outline pixels: those whose square reaches across the outline. In ellipse coordinates s, a
  // pixel's square lies within |s - s_centre| <= 0.7072 * ||inv|| (half its diagonal).
  const double reach = 0.7072 * inv.norm();  // Frobenius norm: bounds the operator norm
  const int n = std::max(1, supersample);
  const double step = 1.0 / n;
  for (int row = 0; row < patch->rows; ++row) {
    float* out = patch->ptr<float>(row);
    for (int col = 0; col < patch->cols; ++col) {
      const Eigen::Vector2d d(origin.x + col - ellipse.center.x(),
                              origin.y + row - ellipse.center.y());
      const double rho = (inv * d).norm();
      if (rho <= 1.0 - reach) {
        out[col] = 1.0f;
        continue;
      }
      if (rho >= 1.0 + reach) {
        out[col] = 0.0f;
        continue;
      }
      double sum = 0.0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          const Eigen::Vector2d p =
              d + Eigen::Vector2d((j + 0.5) * step - 0.5, (i + 0.5) * step - 0.5);
          const Eigen::Vector2d s = inv * p;
          const double r = s.norm();
          // Signed distance to the outline in pixels: (|s| - 1) over the gradient's length.
          double distance;
          if (r < 1e-12) {
            distance = -1e9;
          } else {
            const Eigen::Vector2d gradient = inv.transpose() * (s / r);
            distance = (r - 1.0) / gradient.norm();
          }
          sum += std::clamp(0.5 - distance / step, 0.0, 1.0);
        }
      }
      out[col] = static_cast<float>(sum / (n * n));
    }
  }
}

}  // namespace hamilton
