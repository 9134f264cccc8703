#include "calib/pose_averaging.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/rotation/averaging.h"
#include "core/rotation/conversions.h"

namespace hamilton {

double Median(std::vector<double> values) {
  const size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  const double upper = values[middle];
  if (values.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(values.begin(), values.begin() + middle));
}

namespace {

// Index of the sample with the smallest summed angular distance to all samples, searched over at
// most `max_candidates` evenly spaced candidates.
size_t Medoid(const std::vector<Eigen::Quaterniond>& rotations, int max_candidates) {
  const size_t n = rotations.size();
  const size_t stride = std::max<size_t>(1, n / static_cast<size_t>(max_candidates));
  size_t best = 0;
  double best_sum = INFINITY;
  for (size_t i = 0; i < n; i += stride) {
    double sum = 0.0;
    for (size_t j = 0; j < n; j += stride) sum += AngularDistance(rotations[i], rotations[j]);
    if (sum < best_sum) {
      best_sum = sum;
      best = i;
    }
  }
  return best;
}

}  // namespace

std::string PoseAveragingOptions::Check() const {
  if (!(outlier_factor > 1.0)) return "PoseAveragingOptions: outlier_factor must exceed 1";
  if (!(min_outlier_angle_rad >= 0.0))
    return "PoseAveragingOptions: min_outlier_angle_rad must not be negative";
  if (max_medoid_candidates < 1) return "PoseAveragingOptions: max_medoid_candidates must be >= 1";
  return "";
}

Eigen::Quaterniond RobustMeanRotation(const std::vector<Eigen::Quaterniond>& rotations,
                                      const PoseAveragingOptions& options,
                                      std::vector<bool>* inliers) {
  CheckArgument(!rotations.empty(), "RobustMeanRotation: no rotations");
  const Eigen::Quaterniond medoid =
      rotations[Medoid(rotations, options.max_medoid_candidates)].normalized();
  std::vector<double> distances;
  distances.reserve(rotations.size());
  for (const Eigen::Quaterniond& q : rotations) distances.push_back(AngularDistance(medoid, q));
  const double threshold =
      std::max(options.outlier_factor * Median(distances), options.min_outlier_angle_rad);

  // The chordal L2 mean of the inliers (core/rotation/averaging.h), on the medoid's side.
  std::vector<Eigen::Quaterniond> kept;
  if (inliers) inliers->assign(rotations.size(), false);
  for (size_t i = 0; i < rotations.size(); ++i) {
    if (distances[i] > threshold) continue;
    kept.push_back(rotations[i]);
    if (inliers) (*inliers)[i] = true;
  }
  return InHemisphereOf(AverageRotations(kept).mean, medoid).normalized();
}

Rigid3d RobustMeanPose(const std::vector<Rigid3d>& poses, const PoseAveragingOptions& options) {
  CheckArgument(!poses.empty(), "RobustMeanPose: no poses");
  std::vector<Eigen::Quaterniond> rotations;
  rotations.reserve(poses.size());
  for (const Rigid3d& pose : poses) rotations.push_back(pose.rotation);
  std::vector<bool> inliers;
  const Eigen::Quaterniond rotation = RobustMeanRotation(rotations, options, &inliers);
  Eigen::Vector3d translation;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> values;
    for (size_t i = 0; i < poses.size(); ++i)
      if (inliers[i]) values.push_back(poses[i].translation[axis]);
    translation[axis] = Median(values);
  }
  return Rigid3d(rotation, translation);
}

}  // namespace hamilton
