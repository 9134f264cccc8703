#include "solve/chain_jacobian.h"

#include <ceres/jet.h>

#include "core/rotation/conversions.h"

namespace hamilton {

Eigen::Matrix3d ChainFrames::ParentRotation(const Skeleton& skeleton, int segment) const {
  const int parent = skeleton.segments[segment].parent;
  return parent < 0 ? Eigen::Matrix3d::Identity() : world_from_segment[parent];
}

void ComputeChainFrames(const Skeleton& skeleton, const Eigen::Vector3d& root_translation,
                        const std::vector<Eigen::Quaterniond>& rotations, ChainFrames* frames) {
  const size_t n = skeleton.segments.size();
  frames->world_from_segment.resize(n);
  frames->origin_in_world.resize(n);
  for (size_t s = 0; s < n; ++s) {
    const Eigen::Matrix3d local = rotations[s].toRotationMatrix();
    const int parent = skeleton.segments[s].parent;
    if (parent < 0) {
      frames->world_from_segment[s] = local;
      frames->origin_in_world[s] = root_translation;
      continue;
    }
    const Eigen::Matrix3d& parent_rotation = frames->world_from_segment[parent];
    frames->world_from_segment[s].noalias() = parent_rotation * local;
    frames->origin_in_world[s] =
        frames->origin_in_world[parent] + parent_rotation * skeleton.segments[s].offset_in_parent;
  }
}

Eigen::Matrix<double, 3, Eigen::Dynamic> MarkerJacobian(const Skeleton& skeleton,
                                                        const ChainFrames& frames, int marker,
                                                        Eigen::Vector3d* position) {
  const MarkerAttachment& m = skeleton.markers[marker];
  const Eigen::Vector3d p = frames.origin_in_world[m.segment] +
                            frames.world_from_segment[m.segment] * m.offset_in_segment;
  int depth = 0;
  for (int s = m.segment; s >= 0; s = skeleton.segments[s].parent) ++depth;
  Eigen::Matrix<double, 3, Eigen::Dynamic> jacobian(3, 3 * (depth + 1));
  jacobian.leftCols<3>().setIdentity();
  int column = 3 * depth;  // the chain is walked from the marker's segment up
  for (int s = m.segment; s >= 0; s = skeleton.segments[s].parent, column -= 3)
    jacobian.middleCols<3>(column) = Skew(frames.origin_in_world[s] - p);
  if (position != nullptr) *position = p;
  return jacobian;
}

Eigen::Quaterniond ApplyWorldRotationStep(const Eigen::Matrix3d& parent_rotation,
                                          const Eigen::Vector3d& step_in_world,
                                          const Eigen::Quaterniond& q) {
  return (QuaternionExp(parent_rotation.transpose() * step_in_world) * q).normalized();
}

Eigen::Matrix<double, 4, 3> QuaternionStepJacobian(const Eigen::Matrix3d& parent_rotation,
                                                   const Eigen::Quaterniond& q) {
  // exp(d) q = q + [0, d / 2] q to first order, and [0, d] (w, u) = (-d.u, w d + d x u).
  Eigen::Matrix<double, 4, 3> dq_dd;
  dq_dd.topRows<3>() = 0.5 * (q.w() * Eigen::Matrix3d::Identity() - Skew(q.vec()));
  dq_dd.bottomRows<1>() = -0.5 * q.vec().transpose();
  return dq_dd * parent_rotation.transpose();
}

void RotationPriorResidual(double stiffness_m_per_rad, const Eigen::Quaterniond& target,
                           const Eigen::Matrix3d& parent_rotation, const Eigen::Quaterniond& q,
                           Eigen::Vector3d* residual, Eigen::Matrix3d* jacobian) {
  const Eigen::Quaterniond e = target.conjugate() * q;
  const double scale = e.w() < 0.0 ? -stiffness_m_per_rad : stiffness_m_per_rad;
  *residual = 2.0 * scale * e.vec();
  if (jacobian == nullptr) return;
  const Eigen::Matrix3d target_rotation = target.toRotationMatrix();
  jacobian->noalias() = scale * (e.w() * Eigen::Matrix3d::Identity() - Skew(e.vec())) *
                        (parent_rotation * target_rotation).transpose();
}

bool JointLimitResidual(const JointLimitCost& cost, const Eigen::Matrix3d& parent_rotation,
                        const Eigen::Quaterniond& q, Eigen::Vector3d* residual,
                        Eigen::Matrix3d* jacobian) {
  if (cost.limit().kind == IkJointLimit::Kind::kSwingTwist)
    return SwingTwistLimitResidual(cost, parent_rotation, q, residual, jacobian);
  using Jet = ceres::Jet<double, 4>;
  Jet coefficients[4];
  for (int i = 0; i < 4; ++i) coefficients[i] = Jet(q.coeffs()[i], i);
  Jet r[3];
  cost(coefficients, r);
  Eigen::Matrix<double, 3, 4> dr_dq;
  for (int c = 0; c < 3; ++c) {
    (*residual)[c] = r[c].a;
    dr_dq.row(c) = r[c].v.transpose();
  }
  const bool active = !residual->isZero(0.0);
  if (jacobian != nullptr) {
    if (active)
      jacobian->noalias() = dr_dq * QuaternionStepJacobian(parent_rotation, q);
    else
      jacobian->setZero();
  }
  return active;
}

bool SwingTwistLimitResidual(const JointLimitCost& cost, const Eigen::Matrix3d& parent_rotation,
                             const Eigen::Quaterniond& q, Eigen::Vector3d* residual,
                             Eigen::Matrix3d* jacobian) {
  const IkJointLimit& limit = cost.limit();
  const Eigen::Quaterniond relative =
      cost.segment_axes().conjugate() * q.normalized() * cost.segment_axes();
  double swing = 0.0, twist = 0.0;
  SwingTwistAngles(relative, limit.twist_axis, &swing, &twist);
  const double s = cost.stiffness();
  *residual =
      Eigen::Vector3d(s * LimitExcess(swing, -1.0, limit.swing_max_rad),
                      s * LimitExcess(twist, limit.twist_min_rad, limit.twist_max_rad), 0.0);
  const bool active = !residual->isZero(0.0);
  if (jacobian == nullptr) return active;
  jacobian->setZero();
  if (!active) return active;
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(limit.twist_axis);
  if ((*residual)[0] != 0.0) {
    const Eigen::Vector3d normal = e.cross(relative * e);
    if (normal.norm() > 1e-300) jacobian->row(0) = s * normal.normalized().transpose();
  }
  const double w = relative.w(), along = relative.vec()[limit.twist_axis];
  if ((*residual)[1] != 0.0 && w * w + along * along > 0.0) {
    const Eigen::Vector3d v = relative.vec();
    jacobian->row(1) =
        s * (w * w * e + w * v.cross(e) + along * v).transpose() / (w * w + along * along);
  }
  *jacobian = *jacobian * limit.axes.transpose() * parent_rotation.transpose();
  return active;
}

}  // namespace hamilton
