#pragma once
// Least-squares rigid fit of matched point sets (Kabsch / Umeyama without scale), shared by the
// labelling steps of reconstruct and the initial pose of solve.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"

namespace hamilton {

struct RigidFitOptions {
  // Empty: every point weighs 1. Otherwise one finite, non-negative weight per point; points of
  // weight 0 take no part in the fit (not even in the count of three below).
  std::vector<double> weights = {};
  // Refuse points of `from` whose weighted RMS spread about their weighted centroid in the second
  // principal direction (the square root of the middle eigenvalue of their weighted scatter matrix
  // over the total weight) is below this, metres. 0: no absolute check.
  double min_spread_m = 0.0;
  // Refuse when the second singular value of the weighted cross-covariance is below this times the
  // first (or the first is not positive). 0: no relative check at all.
  double min_spread_ratio = 1e-6;

  // Empty when usable, otherwise what is wrong. Does not see the point count, so it cannot say
  // whether `weights` has the right size; FitRigid checks that.
  std::string Check() const;
};

// to_from minimising sum_i w_i |to_from * from[i] - to[i]|^2 (metres): the proper rotation and the
// translation that carry the points `from` onto their matches `to`, i.e. for points given in frame
// a (`from`) and in frame b (`to`) the transform b_from_a of core/rigid3.h.
// nullopt when fewer than three points have positive weight, or when the points are (nearly)
// collinear by either spread check of `options`, so that the rotation about their line is
// undetermined. Throws std::invalid_argument when the sizes differ or options.Check() fails.
std::optional<Rigid3d> FitRigid(const std::vector<Eigen::Vector3d>& from,
                                const std::vector<Eigen::Vector3d>& to,
                                const RigidFitOptions& options = {});

}  // namespace hamilton
