#pragma once
// Anti-aliased drawing of filled ellipses into float images, with area coverage: each pixel gets
// the share of its square (pixel-centre convention: pixel (u, v) covers [u - 0.5, u + 0.5) x
// [v - 0.5, v + 0.5)) that the ellipse covers. Pixels wholly inside or outside are exact; pixels
// on the outline are supersampled with a one-subsample linear ramp of the signed distance to the
// outline, so the coverage is smooth in the ellipse's position and its intensity-weighted centroid
// is the ellipse's centre to a few thousandths of a pixel.

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace hamilton {

// The ellipse { center + shape * s : |s| <= 1 } (pixels). `shape` must be invertible.
struct PixelEllipse {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Matrix2d shape = Eigen::Matrix2d::Identity();

  // Half the width and height of the bounding box, pixels.
  Eigen::Vector2d HalfExtent() const;
  // Geometric mean of the semi-axes, pixels.
  double MeanRadius() const;
};

// The integer pixel box [x0, x1) x [y0, y1) holding the ellipse grown by `margin` pixels.
cv::Rect EllipseBox(const PixelEllipse& ellipse, double margin);

// Coverage of the ellipse (0..1) for every pixel of `patch` (CV_32F), whose pixel (0, 0) is image
// pixel `origin`. `supersample` subsamples per axis on outline pixels (>= 1). Overwrites `patch`.
void EllipseCoverage(const PixelEllipse& ellipse, cv::Point origin, int supersample,
                     cv::Mat* patch);

}  // namespace hamilton
