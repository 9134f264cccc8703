#pragma once
// Pieces the Ceres problems of calib/ share: the pose manifold of the pose blocks
// (calib/reprojection_error.h), which intrinsics a camera frees, and the solve
// with BundleAdjustmentOptions' settings.

#include <vector>

#include <ceres/ceres.h>

#include "calib/bundle_adjustment.h"
#include "core/camera.h"

namespace hamilton {

using PoseManifold =
    ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>;

// Holds fx..cy and the first num_distortion coefficients of an intrinsics block free, the rest at
// zero (all constant when !refine).
inline void ConfigureIntrinsics(ceres::Problem* problem, double* block, int num_distortion,
                                bool refine) {
  if (!refine) {
    problem->SetParameterBlockConstant(block);
    return;
  }
  std::vector<int> constant;
  for (int i = kK1 + num_distortion; i < kNumIntrinsics; ++i) constant.push_back(i);
  if (!constant.empty())
    problem->SetManifold(block, new ceres::SubsetManifold(kNumIntrinsics, constant));
}

// Solves `problem` with the settings of `options` (DENSE_SCHUR with the elimination `ordering`,
// which the solver takes over; silent; options.progress after each iteration) and returns Ceres's
// summary as a BundleAdjustmentSummary.
BundleAdjustmentSummary SolveBundleAdjustment(const BundleAdjustmentOptions& options,
                                              ceres::ParameterBlockOrdering* ordering,
                                              ceres::Problem* problem);

}  // namespace hamilton
