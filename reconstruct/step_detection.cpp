#include "reconstruct/step_detection.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace hamilton {

std::string StepDetectionOptions::Check() const {
  if (!(min_z > 0.0)) return "step.min_z must be positive";
  if (!(min_shift >= 0.0)) return "step.min_shift must not be negative";
  if (min_segment < 2) return "step.min_segment must be at least 2";
  if (max_steps < 1) return "step.max_steps must be at least 1";
  return "";
}

namespace {

double Median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const auto middle = values.begin() + values.size() / 2;
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// Prefix sums of a series, for the mean of any range in O(1).
class PrefixSums {
 public:
  explicit PrefixSums(const std::vector<Eigen::Vector2d>& series) : sums_(series.size() + 1) {
    sums_[0].setZero();
    for (size_t i = 0; i < series.size(); ++i) sums_[i + 1] = sums_[i] + series[i];
  }
  Eigen::Vector2d Mean(int begin, int end) const {
    return (sums_[end] - sums_[begin]) / static_cast<double>(end - begin);
  }

 private:
  std::vector<Eigen::Vector2d> sums_;
};

struct Split {
  int index = -1;
  double z = 0.0;
};

// The split of [begin, end) with the largest significance (whitened two-mean difference).
Split BestSplit(const PrefixSums& sums, int begin, int end, const Eigen::Vector2d& sigma,
                int min_segment) {
  Split best;
  for (int k = begin + min_segment; k <= end - min_segment; ++k) {
    const double n1 = k - begin, n2 = end - k;
    const Eigen::Vector2d difference = sums.Mean(k, end) - sums.Mean(begin, k);
    const double z = difference.cwiseQuotient(sigma).norm() / std::sqrt(1.0 / n1 + 1.0 / n2);
    if (z > best.z) best = {k, z};
  }
  return best;
}

void Segment(const PrefixSums& sums, int begin, int end, const Eigen::Vector2d& sigma,
             const StepDetectionOptions& options, std::vector<int>* splits) {
  if (static_cast<int>(splits->size()) >= options.max_steps) return;
  const Split split = BestSplit(sums, begin, end, sigma, options.min_segment);
  if (split.index < 0 || split.z < options.min_z) return;
  const double shift = (sums.Mean(split.index, end) - sums.Mean(begin, split.index)).norm();
  if (shift < options.min_shift) return;
  splits->push_back(split.index);
  Segment(sums, begin, split.index, sigma, options, splits);
  Segment(sums, split.index, end, sigma, options, splits);
}

// A running median of 5 per component (shorter at the ends): one or two wild samples (a frame
// whose few matches went wrong) go, steps stay where they are.
std::vector<Eigen::Vector2d> RunningMedian5(const std::vector<Eigen::Vector2d>& series) {
  const int n = static_cast<int>(series.size());
  std::vector<Eigen::Vector2d> out(series.size());
  std::vector<double> window;
  for (int i = 0; i < n; ++i)
    for (int axis = 0; axis < 2; ++axis) {
      window.clear();
      for (int j = std::max(0, i - 2); j <= std::min(n - 1, i + 2); ++j)
        window.push_back(series[j][axis]);
      out[i][axis] = Median(window);
    }
  return out;
}

}  // namespace

Eigen::Vector2d SeriesNoiseFloor(const std::vector<Eigen::Vector2d>& series, double min_sigma) {
  Eigen::Vector2d sigma(min_sigma, min_sigma);
  if (series.size() < 3) return sigma;
  for (int axis = 0; axis < 2; ++axis) {
    std::vector<double> differences;
    for (size_t i = 1; i < series.size(); ++i)
      differences.push_back(series[i][axis] - series[i - 1][axis]);
    const double center = Median(differences);
    for (double& d : differences) d = std::abs(d - center);
    sigma[axis] = std::max(min_sigma, Median(differences) / 0.6745 / std::sqrt(2.0));
  }
  return sigma;
}

std::vector<SeriesStep> FindSteps(const std::vector<Eigen::Vector2d>& series,
                                  const Eigen::Vector2d& sigma,
                                  const StepDetectionOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckArgument(sigma.minCoeff() > 0.0, "FindSteps: sigma must be positive");
  const PrefixSums sums(RunningMedian5(series));
  std::vector<int> splits;
  Segment(sums, 0, static_cast<int>(series.size()), sigma, options, &splits);
  std::sort(splits.begin(), splits.end());
  // Levels and significance between the neighbouring steps, as reported.
  std::vector<SeriesStep> steps;
  for (size_t i = 0; i < splits.size(); ++i) {
    const int begin = i == 0 ? 0 : splits[i - 1];
    const int end = i + 1 == splits.size() ? static_cast<int>(series.size()) : splits[i + 1];
    SeriesStep step;
    step.index = splits[i];
    step.before = sums.Mean(begin, step.index);
    step.after = sums.Mean(step.index, end);
    const double n1 = step.index - begin, n2 = end - step.index;
    step.z =
        (step.after - step.before).cwiseQuotient(sigma).norm() / std::sqrt(1.0 / n1 + 1.0 / n2);
    steps.push_back(step);
  }
  return steps;
}

}  // namespace hamilton
