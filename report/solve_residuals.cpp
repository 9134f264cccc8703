#include "report/solve_residuals.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "report/charts.h"

namespace hamilton::report {

namespace {

bool Solved(const SkeletonPose& pose) {
  if (!pose.root_translation.allFinite()) return false;
  for (const Eigen::Quaterniond& q : pose.rotations)
    if (!q.coeffs().allFinite()) return false;
  return true;
}

// The pose of `row` in skeleton segment order (joints.csv may list segments in another order).
SkeletonPose InSkeletonOrder(const Skeleton& skeleton, const JointsTake& joints,
                             const SkeletonPose& row) {
  SkeletonPose pose = SkeletonPose::Rest(skeleton);
  pose.root_translation = row.root_translation;
  for (size_t j = 0; j < joints.segments.size(); ++j)
    if (const std::optional<int> s = skeleton.FindSegment(joints.segments[j]))
      pose.rotations[*s] = row.rotations[j];
  return pose;
}

std::string Millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", 1000.0 * metres);
  return text;
}

}  // namespace

void AddSolveResiduals(const Skeleton& skeleton, const JointsTake& joints,
                       const MarkerTrajectories& markers, int max_points, Section* section) {
  std::vector<int> observed;  // per skeleton marker: its column in `markers`, -1 when absent
  std::vector<std::string> names;
  for (const MarkerAttachment& marker : skeleton.markers) {
    int column = -1;
    for (int m = 0; m < markers.num_markers(); ++m)
      if (markers.labels[m] == marker.name) column = m;
    observed.push_back(column);
    names.push_back(marker.name);
  }
  const int frames = std::min(markers.num_frames, static_cast<int>(joints.poses.size()));
  std::vector<std::vector<float>> series(
      names.size(), std::vector<float>(frames, std::numeric_limits<float>::quiet_NaN()));
  std::vector<double> sum_squares(names.size(), 0.0);
  std::vector<int> counts(names.size(), 0);
  int unsolved = 0;
  for (int f = 0; f < frames; ++f) {
    const SkeletonPose pose = InSkeletonOrder(skeleton, joints, joints.poses[f]);
    if (!Solved(pose)) {
      ++unsolved;
      continue;
    }
    const std::vector<Eigen::Vector3d> model = MarkerPositions(skeleton, pose);
    for (size_t i = 0; i < names.size(); ++i) {
      if (observed[i] < 0 || !markers.Valid(f, observed[i])) continue;
      const double d = (model[i] - markers.At(f, observed[i])).norm();
      series[i][f] = static_cast<float>(1000.0 * d);
      sum_squares[i] += d * d;
      ++counts[i];
    }
  }
  section->notes.push_back(std::to_string(frames - unsolved) + " of " + std::to_string(frames) +
                           " frames solved.");
  section->charts.push_back(MakeChart("Solve marker residual per marker", "mm", markers.rate_hz,
                                      max_points, names, series));
  Table table{"Solve marker residual", {"marker", "RMS (mm)", "samples"}, {}};
  for (size_t i = 0; i < names.size(); ++i)
    table.rows.push_back({names[i],
                          counts[i] ? Millimetres(std::sqrt(sum_squares[i] / counts[i])) : "-",
                          std::to_string(counts[i])});
  section->tables.push_back(table);
}

}  // namespace hamilton::report
