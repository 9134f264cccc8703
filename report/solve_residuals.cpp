#include "report/solve_residuals.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace hamilton::report {

namespace {

bool Solved(const SkeletonPose& pose) {
  if (!pose.root_translation.allFinite()) return false;
  for (const Eigen::Quaterniond& q : pose.rotations)
    if (!q.coeffs().allFinite()) return false;
  return true;
}

std::string Millimetres(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", 1000.0 * metres);
  return text;
}

std::vector<std::string> MarkerNames(const Skeleton& skeleton) {
  std::vector<std::string> names;
  for (const MarkerAttachment& marker : skeleton.markers) names.push_back(marker.name);
  return names;
}

}  // namespace

SolveResidualDigest::SolveResidualDigest(const Skeleton& skeleton,
                                         const std::vector<std::string>& joints_segments,
                                         const std::vector<std::string>& marker_labels,
                                         double rate_hz, int frames, int max_points)
    : skeleton_(skeleton),
      names_(MarkerNames(skeleton)),
      sum_squares_(names_.size(), 0.0),
      counts_(names_.size(), 0),
      frames_(std::max(0, frames)),
      chart_("Solve marker residual per marker", "mm", rate_hz, frames_, max_points, names_) {
  for (const std::string& name : joints_segments)
    segment_of_.push_back(skeleton.FindSegment(name).value_or(-1));
  for (const std::string& name : names_) {
    int column = -1;  // the last column of that label, as before
    for (size_t m = 0; m < marker_labels.size(); ++m)
      if (marker_labels[m] == name) column = static_cast<int>(m);
    observed_.push_back(column);
  }
}

void SolveResidualDigest::Add(int frame, const SkeletonPose& row_pose,
                              const MarkerTrajectories& chunk, int row) {
  if (frame >= frames_) return;
  // The pose in skeleton segment order (joints.csv may list segments in another order).
  SkeletonPose pose = SkeletonPose::Rest(skeleton_);
  pose.root_translation = row_pose.root_translation;
  for (size_t j = 0; j < segment_of_.size(); ++j)
    if (segment_of_[j] >= 0) pose.rotations[segment_of_[j]] = row_pose.rotations[j];
  if (!Solved(pose)) return;
  ++solved_;
  const std::vector<Eigen::Vector3d> model = MarkerPositions(skeleton_, pose);
  for (size_t i = 0; i < names_.size(); ++i) {
    if (observed_[i] < 0 || !chunk.Valid(row, observed_[i])) continue;
    const double d = (model[i] - chunk.At(row, observed_[i])).norm();
    chart_.Add(static_cast<int>(i), frame, static_cast<float>(1000.0 * d));
    sum_squares_[i] += d * d;
    ++counts_[i];
  }
}

void SolveResidualDigest::Finish(Section* section) const {
  section->notes.push_back(std::to_string(solved_) + " of " + std::to_string(frames_) +
                           " frames solved.");
  section->charts.push_back(chart_.Finish());
  Table table{"Solve marker residual", {"marker", "RMS (mm)", "samples"}, {}};
  for (size_t i = 0; i < names_.size(); ++i)
    table.rows.push_back({names_[i],
                          counts_[i] ? Millimetres(std::sqrt(sum_squares_[i] / counts_[i])) : "-",
                          std::to_string(counts_[i])});
  section->tables.push_back(table);
}

void AddSolveResiduals(const Skeleton& skeleton, const JointsTake& joints,
                       const MarkerTrajectories& markers, int max_points, Section* section) {
  const int frames = std::min(markers.num_frames, static_cast<int>(joints.poses.size()));
  SolveResidualDigest digest(skeleton, joints.segments, markers.labels, markers.rate_hz, frames,
                             max_points);
  for (int f = 0; f < frames; ++f) digest.Add(f, joints.poses[f], markers, f);
  digest.Finish(section);
}

}  // namespace hamilton::report
