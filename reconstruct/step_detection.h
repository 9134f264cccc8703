#pragma once
// Steps in a 2D time series (a camera's per-frame median reprojection residual, pixels): binary
// segmentation with a two-segment mean fit. The noise floor comes from the series itself, robustly
// from its first differences (MAD / 0.6745 / sqrt 2 per component), so a step does not inflate
// it. The series is first cleared of one- and two-sample spikes (a running median of 5, which
// keeps steps where they are). A split is a step when the two means differ by at least `min_shift`
// and by at least `min_z` standard errors of that difference: |m1 - m2| / (sigma sqrt(1/n1 + 1/n2))
// with the components whitened by their own noise floor. Each side of a step is searched again for
// more.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace hamilton {

struct StepDetectionOptions {
  // Least significance of a step in standard errors of the difference of the two means. The
  // largest of n candidate splits of white noise rarely passes 5; 8 leaves room for residuals that
  // are not quite white (slowly varying marker layouts).
  double min_z = 8.0;
  double min_shift = 0.25;  // least size of a step, in the series' units (pixels)
  int min_segment = 6;      // least number of samples on either side of a step
  int max_steps = 8;        // per series
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct SeriesStep {
  int index = 0;                                     // first sample of the new level
  Eigen::Vector2d before = Eigen::Vector2d::Zero();  // mean level before (up to the previous step)
  Eigen::Vector2d after = Eigen::Vector2d::Zero();   // mean level after (up to the next step)
  double z = 0.0;                                    // significance as defined above
};

// The noise floor of each component of `series` (MAD of first differences / 0.6745 / sqrt 2),
// floored at `min_sigma`. Fewer than 3 samples: {min_sigma, min_sigma}.
Eigen::Vector2d SeriesNoiseFloor(const std::vector<Eigen::Vector2d>& series, double min_sigma);

// The steps of `series`, by index; levels and significance are those of the spike-free series.
// `sigma` is its noise floor per component (SeriesNoiseFloor).
std::vector<SeriesStep> FindSteps(const std::vector<Eigen::Vector2d>& series,
                                  const Eigen::Vector2d& sigma,
                                  const StepDetectionOptions& options = {});

}  // namespace hamilton
