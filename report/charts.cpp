#include "report/charts.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/rotation/euler.h"

namespace hamilton::report {

namespace {
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
}  // namespace

int FramesPerBin(int frames, int max_points) {
  if (max_points <= 0 || frames <= max_points) return 1;
  return (frames + max_points - 1) / max_points;
}

std::vector<float> BinMeans(const std::vector<float>& values, int frames_per_bin) {
  const size_t step = static_cast<size_t>(std::max(1, frames_per_bin));
  std::vector<float> means;
  means.reserve(values.size() / step + 1);
  for (size_t begin = 0; begin < values.size(); begin += step) {
    const size_t end = std::min(values.size(), begin + step);
    double sum = 0.0;
    int count = 0;
    for (size_t i = begin; i < end; ++i) {
      if (!std::isfinite(values[i])) continue;
      sum += values[i];
      ++count;
    }
    means.push_back(count > 0 ? static_cast<float>(sum / count) : kNaN);
  }
  return means;
}

Chart MakeChart(std::string title, std::string unit, double rate_hz, int max_points,
                std::vector<std::string> names, const std::vector<std::vector<float>>& series) {
  Chart chart;
  chart.title = std::move(title);
  chart.unit = std::move(unit);
  chart.names = std::move(names);
  const int frames = series.empty() ? 0 : static_cast<int>(series.front().size());
  const int step = FramesPerBin(frames, max_points);
  for (int begin = 0; begin < frames; begin += step) {
    const double centre = begin + 0.5 * (std::min(frames, begin + step) - begin - 1);
    chart.time_s.push_back(static_cast<float>(rate_hz > 0 ? centre / rate_hz : centre));
  }
  for (const std::vector<float>& s : series) chart.series.push_back(BinMeans(s, step));
  return chart;
}

StatusGrid MakeStatusGrid(const MarkerTrajectories& markers, int max_bins) {
  StatusGrid grid;
  grid.markers = markers.labels;
  grid.rate_hz = markers.rate_hz;
  grid.frames_per_bin = FramesPerBin(markers.num_frames, max_bins);
  grid.bins = (markers.num_frames + grid.frames_per_bin - 1) / grid.frames_per_bin;
  grid.codes.assign(static_cast<size_t>(grid.bins) * markers.num_markers(), kStatusMeasured);
  for (int m = 0; m < markers.num_markers(); ++m) {
    for (int bin = 0; bin < grid.bins; ++bin) {
      const int begin = bin * grid.frames_per_bin;
      const int end = std::min(markers.num_frames, begin + grid.frames_per_bin);
      int missing = 0, filled = 0;
      for (int f = begin; f < end; ++f) {
        const float r = markers.residuals[markers.Index(f, m)];
        missing += r < 0.0f;
        filled += r == 0.0f;
      }
      StatusCode code = kStatusMeasured;
      if (missing == end - begin)
        code = kStatusGap;
      else if (missing > 0)
        code = kStatusPartGap;
      else if (filled > 0)
        code = kStatusFilled;
      grid.codes[static_cast<size_t>(m) * grid.bins + bin] = code;
    }
  }
  return grid;
}

Chart ResidualChart(const MarkerTrajectories& markers, int max_points) {
  std::vector<std::vector<float>> series(markers.num_markers(),
                                         std::vector<float>(markers.num_frames, kNaN));
  for (int f = 0; f < markers.num_frames; ++f)
    for (int m = 0; m < markers.num_markers(); ++m) {
      const float r = markers.residuals[markers.Index(f, m)];
      if (r > 0.0f) series[m][f] = 1000.0f * r;
    }
  return MakeChart("Reconstruction residual per marker", "mm", markers.rate_hz, max_points,
                   markers.labels, series);
}

Chart RaysChart(const MarkerTrajectories& markers, int max_points) {
  std::vector<std::vector<float>> series(markers.num_markers(),
                                         std::vector<float>(markers.num_frames, kNaN));
  for (int f = 0; f < markers.num_frames; ++f)
    for (int m = 0; m < markers.num_markers(); ++m) {
      const size_t i = markers.Index(f, m);
      if (markers.residuals[i] > 0.0f) series[m][f] = std::popcount(markers.camera_masks[i]);
    }
  return MakeChart("Rays per marker (cameras 1-7 of the C3D camera mask)", "cameras",
                   markers.rate_hz, max_points, markers.labels, series);
}

std::vector<Chart> JointAngleCharts(const JointsTake& joints, double rate_hz, int max_points) {
  const EulerSequence sequence = EulerSequence::Parse("XYZ");
  const int frames = static_cast<int>(joints.poses.size());
  std::vector<Chart> charts;
  for (size_t s = 0; s < joints.segments.size(); ++s) {
    std::vector<std::vector<float>> xyz(3, std::vector<float>(frames, kNaN));
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    bool started = false;  // unwrap from the first frame with a rotation
    for (int f = 0; f < frames; ++f) {
      const Eigen::Quaterniond& q = joints.poses[f].rotations[s];
      if (!q.coeffs().allFinite()) continue;  // a frame the solver did not solve
      previous = started ? EulerFromQuaternionNear(q, sequence, previous)
                         : EulerFromQuaternion(q, sequence);
      started = true;
      for (int k = 0; k < 3; ++k)
        xyz[k][f] = static_cast<float>(previous[k] * 180.0 / std::numbers::pi);
    }
    charts.push_back(MakeChart(joints.segments[s] + (s == 0 ? " (relative to the world)" : ""),
                               "deg", rate_hz, max_points, {"x", "y", "z"}, xyz));
  }
  return charts;
}

}  // namespace hamilton::report
