#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

namespace {

// observed[s]: segment s, or a segment below it, carries a marker.
std::vector<bool> ObservedSegments(const Skeleton& skeleton) {
  std::vector<bool> observed(skeleton.segments.size(), false);
  for (const MarkerAttachment& marker : skeleton.markers) observed[marker.segment] = true;
  for (int s = static_cast<int>(skeleton.segments.size()) - 1; s > 0; --s)
    if (observed[s]) observed[skeleton.segments[s].parent] = true;
  return observed;
}

// Column of each skeleton segment in a take, by name.
std::vector<int> SegmentColumns(const Skeleton& skeleton, const JointsTake& take,
                                const std::string& what) {
  std::vector<int> columns;
  for (const Segment& segment : skeleton.segments) {
    auto it = std::find(take.segments.begin(), take.segments.end(), segment.name);
    CheckInput(it != take.segments.end(), what, "",
               "has no rotations for segment '" + segment.name + "'");
    columns.push_back(static_cast<int>(it - take.segments.begin()));
  }
  return columns;
}

}  // namespace

SolveEvaluation EvaluateSolve(const Skeleton& skeleton, const JointsTake& solved,
                              const JointsTake& truth, const MarkerTrajectories& observed) {
  SolveEvaluation result;
  const std::vector<int> solved_columns = SegmentColumns(skeleton, solved, "joints.csv");
  const std::vector<int> truth_columns = SegmentColumns(skeleton, truth, "truth/joints.csv");
  const std::vector<bool> is_observed = ObservedSegments(skeleton);
  const int frames = static_cast<int>(std::min(solved.poses.size(), truth.poses.size()));

  double total_squared = 0.0;
  long total_count = 0;
  std::vector<double> frame_squared(frames, 0.0);
  int observed_segments = 0;
  for (size_t s = 0; s < skeleton.segments.size(); ++s) {
    if (!is_observed[s]) {
      result.unobserved_segments.push_back(skeleton.segments[s].name);
      continue;
    }
    double squared = 0.0;
    for (int f = 0; f < frames; ++f) {
      const Eigen::Quaterniond& a = solved.poses[f].rotations[solved_columns[s]];
      const Eigen::Quaterniond& b = truth.poses[f].rotations[truth_columns[s]];
      const double angle_deg = a.angularDistance(b) * 180.0 / M_PI;
      squared += angle_deg * angle_deg;
      frame_squared[f] += angle_deg * angle_deg;
      result.joint_angle_max_deg = std::max(result.joint_angle_max_deg, angle_deg);
    }
    result.segments.push_back(skeleton.segments[s].name);
    result.per_segment_rmse_deg.push_back(frames > 0 ? std::sqrt(squared / frames) : 0.0);
    total_squared += squared;
    total_count += frames;
    ++observed_segments;
  }
  for (int f = 0; f < frames; ++f)
    result.joint_angle_rmse_per_frame_deg.push_back(
        observed_segments > 0 ? std::sqrt(frame_squared[f] / observed_segments)
                              : std::numeric_limits<double>::quiet_NaN());
  result.joint_angle_rmse_deg = total_count > 0 ? std::sqrt(total_squared / total_count) : 0.0;

  // Marker residuals: the model's markers against the observations, by label.
  std::vector<int> observed_column(skeleton.markers.size(), -1);
  for (size_t k = 0; k < skeleton.markers.size(); ++k)
    for (int m = 0; m < observed.num_markers(); ++m)
      if (observed.labels[m] == skeleton.markers[k].name) observed_column[k] = m;
  double residual_squared = 0.0;
  long residual_count = 0;
  for (int f = 0; f < std::min<int>(static_cast<int>(solved.poses.size()), observed.num_frames);
       ++f) {
    SkeletonPose pose = solved.poses[f];
    std::vector<Eigen::Quaterniond> ordered;
    for (size_t s = 0; s < skeleton.segments.size(); ++s)
      ordered.push_back(pose.rotations[solved_columns[s]]);
    pose.rotations = ordered;
    const std::vector<Eigen::Vector3d> model = MarkerPositions(skeleton, pose);
    for (size_t k = 0; k < skeleton.markers.size(); ++k) {
      const int m = observed_column[k];
      if (m < 0 || !observed.Valid(f, m)) continue;
      residual_squared += (model[k] - observed.At(f, m)).squaredNorm();
      ++residual_count;
    }
  }
  result.marker_residual_rmse_mm =
      residual_count > 0 ? 1000.0 * std::sqrt(residual_squared / residual_count) : 0.0;
  return result;
}

}  // namespace hamilton
