#pragma once
// Least-squares rigid fit (Kabsch / Umeyama without scale): the rotation and translation that carry
// points given in frame `a` onto their matches in frame `b`. Used to initialise the first frame of
// an IK solve from the markers of one segment.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"

namespace hamilton {

// b_from_a minimising sum_i w_i |b_from_a * points_in_a[i] - points_in_b[i]|^2 (metres).
// `weights` may be empty (all 1); otherwise one non-negative weight per point.
// Returns nullopt when fewer than 3 points have positive weight or when they are (nearly)
// collinear, so that the rotation about their line is undetermined: the second singular value of
// the weighted cross-covariance below `min_spread_ratio` times the first.
std::optional<Rigid3d> FitRigid(const std::vector<Eigen::Vector3d>& points_in_a,
                                const std::vector<Eigen::Vector3d>& points_in_b,
                                const std::vector<double>& weights = {},
                                double min_spread_ratio = 1e-6);

}  // namespace hamilton
