#pragma once
// Noise propagation for the SCoRE tests (score_joint_centre_test, calibrate_subject_test): how far
// marker noise of sigma per coordinate moves a centre found by SCoRE (solve/score_joint_centre.h),
// to first order, so that the tests' tolerances follow from the noise they inject.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/rigid3.h"
#include "core/skeleton.h"

namespace hamilton::testing {

// The noise of a point carried by a rigid fit of `markers` (any frame) with isotropic noise sigma,
// per component: the translation sigma / sqrt(n), plus the rotation's noise (at most
// sigma / sqrt(lambda_2 + lambda_3) radians, the smallest moment of the markers about an axis
// through their centroid) times the point's distance from the centroid.
inline double CarriedPointSigma(const std::vector<Eigen::Vector3d>& markers,
                                const Eigen::Vector3d& point, double sigma) {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& m : markers) centroid += m;
  centroid /= static_cast<double>(markers.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& m : markers) scatter += (m - centroid) * (m - centroid).transpose();
  const Eigen::Vector3d lambda =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues();
  const double n = static_cast<double>(markers.size());
  const double lever = (point - centroid).norm();
  return sigma * std::sqrt(1.0 / n + lever * lever / (lambda(0) + lambda(1)));
}

// How much a unit per-component noise of SCoRE's right-hand side moves the parent's centre (3D
// norm, RMS), from the true transforms: sqrt(trace) of the parent block of (A^T A)^-1, or for a
// hinge (ScoreHingeCentre) of the pseudo-inverse without A's smallest singular value (the axis).
inline double ScoreCentreGain(const std::vector<Rigid3d>& parent, const std::vector<Rigid3d>& child,
                              bool hinge) {
  Eigen::MatrixXd a(3 * parent.size(), 6);
  for (size_t f = 0; f < parent.size(); ++f)
    a.block(3 * f, 0, 3, 6) << parent[f].RotationMatrix(), -child[f].RotationMatrix();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinV);
  double sum = 0.0;
  for (int k = 0; k < (hinge ? 5 : 6); ++k)
    sum += svd.matrixV().col(k).head<3>().squaredNorm() /
           (svd.singularValues()(k) * svd.singularValues()(k));
  return std::sqrt(sum);
}

// A segment's origin (its joint with the parent) in the world at the rest pose.
inline Eigen::Vector3d RestOrigin(const Skeleton& skeleton, const std::string& segment) {
  return ForwardKinematics(skeleton, SkeletonPose::Rest(skeleton))[*skeleton.FindSegment(segment)]
      .translation;
}

// world_from_segment of every pose relative to the rest pose: the motion SegmentMotion
// (solve/functional_centres.h) fits to the markers when the static trial is the rest pose,
// without the noise.
inline std::vector<Rigid3d> MotionFromRest(const Skeleton& skeleton,
                                           const std::vector<SkeletonPose>& poses, int segment) {
  const Rigid3d rest = ForwardKinematics(skeleton, SkeletonPose::Rest(skeleton))[segment];
  std::vector<Rigid3d> out;
  for (const SkeletonPose& pose : poses)
    out.push_back(ForwardKinematics(skeleton, pose)[segment] * rest.Inverse());
  return out;
}

// The rest-pose world positions of the markers on `segment`.
inline std::vector<Eigen::Vector3d> RestMarkers(const Skeleton& skeleton, int segment) {
  const std::vector<Eigen::Vector3d> all = MarkerPositions(skeleton, SkeletonPose::Rest(skeleton));
  std::vector<Eigen::Vector3d> out;
  for (size_t m = 0; m < skeleton.markers.size(); ++m)
    if (skeleton.markers[m].segment == segment) out.push_back(all[m]);
  return out;
}

// 4 sigma of SCoRE's first-order error (metres, a 3D norm) for the joint at `child`'s origin
// over `poses` with marker noise sigma_m per coordinate: the noise the parent's and the child's
// fits carry to the centre, through the system's gain (a hinge's across its axis).
inline double ScoreBoundM(const Skeleton& skeleton, const std::vector<SkeletonPose>& poses,
                          const std::string& child_name, double sigma_m, bool hinge) {
  const int child = *skeleton.FindSegment(child_name);
  const int parent = skeleton.segments[child].parent;
  const Eigen::Vector3d centre = RestOrigin(skeleton, child_name);
  const double sigma_b =
      std::hypot(CarriedPointSigma(RestMarkers(skeleton, parent), centre, sigma_m),
                 CarriedPointSigma(RestMarkers(skeleton, child), centre, sigma_m));
  return 4.0 * sigma_b *
         ScoreCentreGain(MotionFromRest(skeleton, poses, parent),
                         MotionFromRest(skeleton, poses, child), hinge);
}

}  // namespace hamilton::testing
