#include "calib/ceres_helpers.h"

#include <memory>

namespace hamilton {

namespace {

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

}  // namespace

BundleAdjustmentSummary SolveBundleAdjustment(const BundleAdjustmentOptions& options,
                                              ceres::ParameterBlockOrdering* ordering,
                                              ceres::Problem* problem) {
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_SCHUR;
  solver_options.linear_solver_ordering.reset(ordering);
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.num_threads = options.num_threads;
  solver_options.logging_type = ceres::SILENT;
  solver_options.minimizer_progress_to_stdout = false;
  std::unique_ptr<ProgressCallback> callback;
  if (options.progress) {
    callback = std::make_unique<ProgressCallback>(options.progress);
    solver_options.callbacks.push_back(callback.get());
  }

  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, problem, &summary);

  BundleAdjustmentSummary result;
  result.usable = summary.IsSolutionUsable();
  result.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.message = summary.message;
  result.iterations = static_cast<int>(summary.iterations.size()) - 1;
  result.initial_cost = summary.initial_cost;
  result.final_cost = summary.final_cost;
  result.num_residuals = summary.num_residuals_reduced;
  result.num_free_parameters = summary.num_effective_parameters_reduced;
  result.time_s = summary.total_time_in_seconds;
  return result;
}

}  // namespace hamilton
