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

Chart MakeChart(std::string title, std::string unit, double rate_hz, int max_points,
                std::vector<std::string> names, const std::vector<std::vector<float>>& series) {
  const int frames = series.empty() ? 0 : static_cast<int>(series.front().size());
  ChartBuilder chart(std::move(title), std::move(unit), rate_hz, frames, max_points,
                     std::move(names));
  for (size_t s = 0; s < series.size(); ++s)
    for (int f = 0; f < static_cast<int>(series[s].size()); ++f)
      chart.Add(static_cast<int>(s), f, series[s][f]);
  return chart.Finish();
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

JointAngleDigest::JointAngleDigest(const std::vector<std::string>& segments, double rate_hz,
                                   int frames, int max_points)
    : unwrap_(segments.size()) {
  for (size_t s = 0; s < segments.size(); ++s)
    charts_.emplace_back(segments[s] + (s == 0 ? " (relative to the world)" : ""), "deg", rate_hz,
                         frames, max_points, std::vector<std::string>{"x", "y", "z"});
}

void JointAngleDigest::Add(const std::vector<SkeletonPose>& poses, int first_frame) {
  const EulerSequence sequence = EulerSequence::Parse("XYZ");
  for (size_t s = 0; s < charts_.size(); ++s) {
    Unwrap& u = unwrap_[s];
    for (size_t i = 0; i < poses.size(); ++i) {
      const Eigen::Quaterniond& q = poses[i].rotations[s];
      if (!q.coeffs().allFinite()) continue;  // a frame the solver did not solve
      u.previous = u.started ? EulerFromQuaternionNear(q, sequence, u.previous)
                             : EulerFromQuaternion(q, sequence);
      u.started = true;
      for (int k = 0; k < 3; ++k)
        charts_[s].Add(k, first_frame + static_cast<int>(i),
                       static_cast<float>(u.previous[k] * 180.0 / std::numbers::pi));
    }
  }
}

std::vector<Chart> JointAngleDigest::Finish() const {
  std::vector<Chart> charts;
  for (const ChartBuilder& chart : charts_) charts.push_back(chart.Finish());
  return charts;
}

std::vector<Chart> JointAngleCharts(const JointsTake& joints, double rate_hz, int max_points) {
  JointAngleDigest digest(joints.segments, rate_hz, static_cast<int>(joints.poses.size()),
                          max_points);
  digest.Add(joints.poses, 0);
  return digest.Finish();
}

}  // namespace hamilton::report
