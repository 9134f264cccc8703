#pragma once
// Pieces the Ceres problems of calib/ share: the pose manifold of the pose blocks
// (calib/reprojection_error.h), a progress callback, and which intrinsics a camera frees.

#include <functional>
#include <vector>

#include <ceres/ceres.h>

#include "core/camera.h"

namespace hamilton {

using PoseManifold =
    ceres::ProductManifold<ceres::EigenQuaternionManifold, ceres::EuclideanManifold<3>>;

// Calls `progress(iteration, cost)` after each iteration of a solve.
class ProgressCallback : public ceres::IterationCallback {
 public:
  explicit ProgressCallback(const std::function<void(int, double)>& progress)
      : progress_(progress) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    progress_(summary.iteration, summary.cost);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const std::function<void(int, double)>& progress_;
};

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

}  // namespace hamilton
