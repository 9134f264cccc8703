#pragma once
// Robust averages of rotations and rigid transforms that should agree (the same relative pose seen
// through many board views): outlier views, such as a planar PnP that chose the mirrored pose, must
// not drag the mean.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/rigid3.h"

namespace hamilton {

struct PoseAveragingOptions {
  // Samples farther than this many times the median angular distance from the medoid rotation are
  // outliers...
  double outlier_factor = 3.0;
  // ...but never those closer than this (radians): exact agreement would otherwise reject noise.
  double min_outlier_angle_rad = 1e-3;
  // Medoid search is quadratic: at most this many samples, evenly spread, are candidates.
  int max_medoid_candidates = 200;

  std::string Check() const;
};

// The median of `values` (the mean of the two middle ones for an even count); values not empty.
double Median(std::vector<double> values);

// The chordal L2 mean of the inliers around the medoid (the sample with the smallest summed angular
// distance to the others). `inliers`, when given, receives one flag per sample. Requires at least
// one sample.
Eigen::Quaterniond RobustMeanRotation(const std::vector<Eigen::Quaterniond>& rotations,
                                      const PoseAveragingOptions& options,
                                      std::vector<bool>* inliers = nullptr);

// The robust mean rotation, and the component-wise median translation of its inliers.
Rigid3d RobustMeanPose(const std::vector<Rigid3d>& poses, const PoseAveragingOptions& options);

}  // namespace hamilton
