#pragma once
// Helpers of the tests that compare the dense IK's analytic Jacobians (solve/chain_jacobian.h)
// with Ceres's automatic ones: Ceres's ambient quaternion Jacobians carried into the world tangent,
// one-quaternion costs evaluated, and the parameter blocks of a marker cost.

#include <vector>

#include <ceres/cost_function.h>
#include <ceres/manifold.h>
#include <gtest/gtest.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/skeleton.h"
#include "solve/marker_cost.h"

namespace hamilton::testing {

// Ceres's tangent d of EigenQuaternionManifold at q is w = 2 R_wp d in solve/chain_jacobian.h's,
// so an ambient Jacobian A (rows x 4) is A P(q) R_wp^T / 2 there, P the manifold's PlusJacobian.
inline Eigen::MatrixXd ToWorldTangent(const Eigen::MatrixXd& ambient, const Eigen::Quaterniond& q,
                                      const Eigen::Matrix3d& parent_rotation) {
  Eigen::Matrix<double, 4, 3, Eigen::RowMajor> plus;
  ceres::EigenQuaternionManifold().PlusJacobian(q.coeffs().data(), plus.data());
  return 0.5 * ambient * plus * parent_rotation.transpose();
}

// A 3-residual cost of one quaternion block at q: residual and ambient Jacobian.
struct QuaternionCostValue {
  Eigen::Vector3d residual;
  Eigen::Matrix<double, 3, 4, Eigen::RowMajor> ambient;
};
inline QuaternionCostValue EvaluateQuaternionCost(const ceres::CostFunction& cost,
                                                  const Eigen::Quaterniond& q) {
  const double* parameters[] = {q.coeffs().data()};
  QuaternionCostValue out;
  double* jacobians[] = {out.ambient.data()};
  EXPECT_TRUE(cost.Evaluate(parameters, out.residual.data(), jacobians));
  return out;
}

// The parameter blocks of a marker cost (solve/marker_cost.h): [t, q_chain[0], ...], x y z w.
inline std::vector<std::vector<double>> MarkerCostBlocks(const SkeletonPose& pose,
                                                         const std::vector<int>& chain) {
  std::vector<std::vector<double>> blocks{
      {pose.root_translation.x(), pose.root_translation.y(), pose.root_translation.z()}};
  for (const int s : chain) {
    const Eigen::Quaterniond& q = pose.rotations[s];
    blocks.push_back({q.x(), q.y(), q.z(), q.w()});
  }
  return blocks;
}

// The Ceres marker cost of skeleton.markers[marker] at `pose`: its chain, residual, and ambient
// Jacobians (translation, then one per chain quaternion).
struct MarkerCostValue {
  std::vector<int> chain;
  Eigen::Vector3d residual;
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> translation;
  std::vector<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> rotations;
};
inline MarkerCostValue EvaluateMarkerCost(const Skeleton& skeleton, int marker,
                                          const Eigen::Vector3d& observed,
                                          const SkeletonPose& pose) {
  MarkerCostValue out;
  out.chain = SegmentChain(skeleton, skeleton.markers[marker].segment);
  std::vector<std::vector<double>> blocks = MarkerCostBlocks(pose, out.chain);
  std::vector<double*> parameters;
  for (auto& b : blocks) parameters.push_back(b.data());
  out.rotations.resize(out.chain.size());
  std::vector<double*> jacobians{out.translation.data()};
  for (auto& a : out.rotations) jacobians.push_back(a.data());
  const auto cost = MakeMarkerCost(skeleton, marker, observed.data());
  EXPECT_TRUE(cost->Evaluate(parameters.data(), out.residual.data(), jacobians.data()));
  return out;
}

}  // namespace hamilton::testing
