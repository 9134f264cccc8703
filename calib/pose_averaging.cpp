#include "calib/pose_averaging.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "core/error.h"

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
    for (size_t j = 0; j < n; j += stride) sum += RotationAngle(rotations[i], rotations[j]);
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

double RotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // 2 atan2(|vec|, |w|) of a^-1 b is accurate at small angles, unlike 2 acos(dot).
  const Eigen::Quaterniond d = a.normalized().conjugate() * b.normalized();
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

Eigen::Quaterniond RobustMeanRotation(const std::vector<Eigen::Quaterniond>& rotations,
                                      const PoseAveragingOptions& options,
                                      std::vector<bool>* inliers) {
  CheckArgument(!rotations.empty(), "RobustMeanRotation: no rotations");
  const Eigen::Quaterniond medoid =
      rotations[Medoid(rotations, options.max_medoid_candidates)].normalized();
  std::vector<double> distances;
  distances.reserve(rotations.size());
  for (const Eigen::Quaterniond& q : rotations) distances.push_back(RotationAngle(medoid, q));
  const double threshold =
      std::max(options.outlier_factor * Median(distances), options.min_outlier_angle_rad);

  // Chordal L2 mean: the dominant eigenvector of sum q q^T over the inliers (sign-free).
  Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
  if (inliers) inliers->assign(rotations.size(), false);
  for (size_t i = 0; i < rotations.size(); ++i) {
    if (distances[i] > threshold) continue;
    const Eigen::Vector4d q = rotations[i].normalized().coeffs();
    scatter += q * q.transpose();
    if (inliers) (*inliers)[i] = true;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(scatter);
  Eigen::Quaterniond mean;
  mean.coeffs() = solver.eigenvectors().col(3);
  if (mean.coeffs().dot(medoid.coeffs()) < 0.0) mean.coeffs() = -mean.coeffs();
  return mean.normalized();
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
