#pragma once
// Analytic Jacobians of the kinematic chain, for the dense IK solver (solve/dense_ik_solver.h).
//
// Tangent space. The rotation q_s of segment s (relative to its parent, solve/marker_cost.h) is
// perturbed by a rotation vector w_s in the WORLD frame about the segment's origin o_s:
//
//   world_from_s  <-  exp(w_s) world_from_s,   i.e.   q_s  <-  exp(R_wp^T w_s) q_s,
//
// with R_wp the world rotation of the parent (the identity for the root). Such a perturbation turns
// the whole subtree of s rigidly about o_s, so a point p carried by the subtree moves by
// w_s x (p - o_s): its Jacobian is
//
//   d p / d w_s = [o_s - p]_x          (3x3, metres per radian)
//   d p / d t   = I                    (the root translation t)
//
// for every segment s of the point's chain, and zero for the others. That is the whole of the
// marker Jacobian: one skew matrix per ancestor, from the world origins of one forward-kinematics
// pass. Ceres's EigenQuaternionManifold perturbs the same rotation as q_s <- Exp(d) q_s with Exp(d)
// a rotation by 2 |d| about d in the parent's frame, so w_s = 2 R_wp d (AnalyticMarkerCost
// converts, solve/analytic_marker_cost.h).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/rigid3.h"
#include "core/skeleton.h"
#include "solve/joint_limit_cost.h"

namespace hamilton {

// World rotation and origin of every segment of a pose (one forward-kinematics pass).
struct ChainFrames {
  std::vector<Eigen::Matrix3d> world_from_segment;  // rotations
  std::vector<Eigen::Vector3d> origin_in_world;     // metres

  // The world rotation of `segment`'s parent, the identity for the root.
  Eigen::Matrix3d ParentRotation(const Skeleton& skeleton, int segment) const;
};

// Fills `frames` (resized) from the root translation and the rotations (unit quaternions, one per
// segment, relative to the parent).
void ComputeChainFrames(const Skeleton& skeleton, const Eigen::Vector3d& root_translation,
                        const std::vector<Eigen::Quaterniond>& rotations, ChainFrames* frames);

// The world position p of skeleton.markers[marker] at `frames`, and its Jacobian with respect to
// [t, w_{chain[0]}, ..., w_{chain[k]}] (3 x 3 (k + 2)), chain = SegmentChain(skeleton,
// marker.segment): [I, [o_{chain[0]} - p]_x, ..., [o_{chain[k]} - p]_x], unweighted.
Eigen::Matrix<double, 3, Eigen::Dynamic> MarkerJacobian(const Skeleton& skeleton,
                                                        const ChainFrames& frames, int marker,
                                                        Eigen::Vector3d* position);

// q <- exp(R_wp^T w) q, normalised: the step of the tangent space above.
Eigen::Quaterniond ApplyWorldRotationStep(const Eigen::Matrix3d& parent_rotation,
                                          const Eigen::Vector3d& step_in_world,
                                          const Eigen::Quaterniond& q);

// d q / d w (4x3, rows in Eigen's coefficient order x, y, z, w) at w = 0.
Eigen::Matrix<double, 4, 3> QuaternionStepJacobian(const Eigen::Matrix3d& parent_rotation,
                                                   const Eigen::Quaterniond& q);

// The rotation prior of solve/marker_cost.h (RotationPriorCost): r = 2 s sign vec(q_ref^* q), and
// its Jacobian in the tangent space above,
//
//   d r / d w = s sign (e_w I - [e_v]_x) R_ref^T R_wp^T,   e = q_ref^* q,
//
// from q_ref^* exp(d) q = [0, R_ref^T d / 2] e to first order (d = R_wp^T w).
void RotationPriorResidual(double stiffness_m_per_rad, const Eigen::Quaterniond& target,
                           const Eigen::Matrix3d& parent_rotation, const Eigen::Quaterniond& q,
                           Eigen::Vector3d* residual, Eigen::Matrix3d* jacobian);

// The joint limit cost of solve/joint_limit_cost.h at q and its Jacobian in the tangent space
// above. Euler limits: the same functor, differentiated by ceres::Jet with respect to the
// quaternion's coefficients, times d q / d w. Swing-twist limits: SwingTwistLimitResidual.
// Returns false (residual and Jacobian zero) inside the limits.
bool JointLimitResidual(const JointLimitCost& cost, const Eigen::Matrix3d& parent_rotation,
                        const Eigen::Quaterniond& q, Eigen::Vector3d* residual,
                        Eigen::Matrix3d* jacobian);

// A swing-twist limit's residual (JointLimitCost's, to round-off) with its analytic Jacobian. With
// A the segment's anatomical axes and q_rel = A^* q A = (w, v), the step w turns q_rel on the left
// by d = A^T R_wp^T w, so with e the twist axis and b = q_rel e
//
//   d swing / d d = unit(e x b)^T                          (cos swing = e . b)
//   d twist / d d = (w^2 e + w (v x e) + v_e v)^T / (w^2 + v_e^2)   (twist = 2 atan2(v_e, w)),
//
// both unchanged by q -> -q; rows times the stiffness, then times A^T R_wp^T. At a swing of
// exactly pi the swing row is zero (its direction is undefined).
bool SwingTwistLimitResidual(const JointLimitCost& cost, const Eigen::Matrix3d& parent_rotation,
                             const Eigen::Quaterniond& q, Eigen::Vector3d* residual,
                             Eigen::Matrix3d* jacobian);

}  // namespace hamilton
