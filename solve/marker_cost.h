#pragma once
// Cost functors of the per-frame inverse kinematics (solve/ik_problem.h), in the style of Ceres's
// examples/slam/pose_graph_3d/pose_graph_3d_error_term.h: the derivation above each functor,
// Eigen::Map over the raw parameter pointers, constant model data.
//
// Parameter blocks (Ceres memory layout):
//   root translation   double[3], metres, world frame
//   segment rotation   double[4], Eigen's quaternion memory order x, y, z, w, on
//                      ceres::EigenQuaternionManifold; relative to the parent (the root's relative
//                      to the world), identity at rest.
//
// The observations (and prior targets) change from frame to frame while the Problem is reused, so
// the functors read them through a pointer into the IK workspace that owns them (IkProblem). The
// pointee is only read, and only between frames is it written.

#include <memory>
#include <tuple>
#include <utility>
#include <vector>

#include <ceres/autodiff_cost_function.h>
#include <ceres/cost_function.h>
#include <ceres/dynamic_autodiff_cost_function.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/skeleton.h"

namespace hamilton {

// The chain of segments a marker depends on: chain[0] is the root, chain.back() the marker's
// segment; each is the parent of the next.
std::vector<int> SegmentChain(const Skeleton& skeleton, int segment);

// Marker residual. Let s_0 (root), s_1, ..., s_k be the chain from the root to the marker's
// segment, t the root translation, q_j the rotation of s_j relative to its parent, o_j the rest
// offset of s_j in the frame of s_{j-1} (Segment::offset_in_parent) and m the marker's offset in
// the frame of s_k. Forward kinematics (world_from_s_k = [q_0 | t] [q_1 | o_1] ... [q_k | o_k])
// gives the marker's world position
//
//   p(t, q_0, ..., q_k) = t + q_0 (o_1 + q_1 (o_2 + ... + q_{k-1} (o_k + q_k m) ... ))
//
// evaluated from the leaf inwards (k + 1 quaternion-vector products). With y the observed position
// (world, metres) and w the marker's weight (MarkerAttachment::weight), the residual is
//
//   r = w (p - y)        3 values, metres.
//
// Its Jacobian depends on t and on the rotations of the chain only, so every marker is its own
// residual block over 1 + (k + 1) parameter blocks and automatic differentiation differentiates a
// short chain rather than the whole skeleton.
class MarkerResidual {
 public:
  // `chain_offsets[j]` is o_j (entry 0, the root's, is unused); `observed_in_world` points at 3
  // doubles that outlive the functor.
  MarkerResidual(std::vector<Eigen::Vector3d> chain_offsets, const Eigen::Vector3d& marker_offset,
                 double weight, const double* observed_in_world)
      : chain_offsets_(std::move(chain_offsets)),
        marker_offset_(marker_offset),
        weight_(weight),
        observed_in_world_(observed_in_world) {}

  int chain_length() const { return static_cast<int>(chain_offsets_.size()); }

  // `rotations[j]` points at q_j (x, y, z, w). kChain > 0 when the chain length is known at compile
  // time (it then equals chain_length()).
  template <int kChain = -1, typename T>
  bool Evaluate(const T* root_translation, const T* const* rotations, T* residual_ptr) const {
    using Vector3T = Eigen::Matrix<T, 3, 1>;
    const int k = (kChain > 0 ? kChain : chain_length()) - 1;
    Vector3T p = marker_offset_.cast<T>();
    for (int j = k; j >= 1; --j) {
      const Eigen::Map<const Eigen::Quaternion<T>> q(rotations[j]);
      p = chain_offsets_[j].cast<T>() + q * p;
    }
    const Eigen::Map<const Eigen::Quaternion<T>> q_root(rotations[0]);
    const Eigen::Map<const Vector3T> t(root_translation);
    const Eigen::Map<const Eigen::Vector3d> y(observed_in_world_);
    Eigen::Map<Vector3T> residual(residual_ptr);
    residual = T(weight_) * (t + q_root * p - y.cast<T>());
    return true;
  }

 private:
  const std::vector<Eigen::Vector3d> chain_offsets_;
  const Eigen::Vector3d marker_offset_;
  const double weight_;
  const double* const observed_in_world_;
};

// The fixed-size functor for AutoDiffCostFunction<_, 3, 3, 4 x kChain>: Ceres calls it with the
// root translation, then kChain rotations, then the residual.
template <int kChain>
class FixedChainMarkerCost {
 public:
  explicit FixedChainMarkerCost(MarkerResidual residual) : residual_(std::move(residual)) {}

  template <typename T, typename... Rest>
  bool operator()(const T* root_translation, Rest... rest) const {
    static_assert(sizeof...(Rest) == kChain + 1, "kChain rotations and a residual");
    return Call(root_translation, std::forward_as_tuple(rest...),
                std::make_index_sequence<kChain>());
  }

 private:
  template <typename T, typename Tuple, size_t... I>
  bool Call(const T* root_translation, const Tuple& args, std::index_sequence<I...>) const {
    const T* const rotations[] = {std::get<I>(args)...};
    return residual_.Evaluate<kChain>(root_translation, rotations, std::get<kChain>(args));
  }

  MarkerResidual residual_;
};

// The variable-size functor (DynamicAutoDiffCostFunction) for chains longer than
// kMaxFixedMarkerChain: parameters[0] the translation, parameters[1 + j] the rotation q_j.
class DynamicChainMarkerCost {
 public:
  explicit DynamicChainMarkerCost(MarkerResidual residual) : residual_(std::move(residual)) {}
  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    return residual_.Evaluate(parameters[0], parameters + 1, residual);
  }

 private:
  MarkerResidual residual_;
};

inline constexpr int kMaxFixedMarkerChain = 12;

// The cost function of one marker of `skeleton` (index into Skeleton::markers), over the parameter
// blocks [root translation, q_{chain[0]}, ..., q_{chain[k]}] with chain = SegmentChain(skeleton,
// marker.segment). Fixed-size automatic differentiation up to kMaxFixedMarkerChain segments.
std::unique_ptr<ceres::CostFunction> MakeMarkerCost(const Skeleton& skeleton, int marker,
                                                    const double* observed_in_world);

// Rotation prior. With q the segment's rotation and q_ref a target (the previous frame's solution,
// identity at the first frame), the error rotation e = q_ref^* q has, for small angles,
// 2 vec(e) ~ the rotation vector of e (radians); the sign of e is chosen with e.w >= 0 so that the
// residual measures the short way round. With s the stiffness (metres per radian), the residual
//
//   r = s * 2 vec(e)      3 values, metres
//
// is commensurate with the marker residuals: it weighs a change of one radian like s metres of
// marker error. It makes the problem well posed where markers leave rotations undetermined (the
// twist of a segment with collinear markers) at a negligible bias elsewhere.
class RotationPriorCost {
 public:
  // `target` points at 4 doubles (x, y, z, w) that outlive the functor.
  RotationPriorCost(double stiffness_m_per_rad, const double* target)
      : stiffness_(stiffness_m_per_rad), target_(target) {}

  template <typename T>
  bool operator()(const T* rotation_ptr, T* residual_ptr) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q(rotation_ptr);
    const Eigen::Map<const Eigen::Quaterniond> q_ref(target_);
    const Eigen::Quaternion<T> e = q_ref.conjugate().cast<T>() * q;
    const T sign = e.w() < T(0) ? T(-1) : T(1);
    Eigen::Map<Eigen::Matrix<T, 3, 1>> residual(residual_ptr);
    residual = (T(2.0 * stiffness_) * sign) * e.vec();
    return true;
  }

  static std::unique_ptr<ceres::CostFunction> Create(double stiffness_m_per_rad,
                                                     const double* target) {
    return std::make_unique<ceres::AutoDiffCostFunction<RotationPriorCost, 3, 4>>(
        new RotationPriorCost(stiffness_m_per_rad, target));
  }

 private:
  const double stiffness_;
  const double* const target_;
};

}  // namespace hamilton
