#include "solve/solve_take.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <iomanip>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "solve/initial_pose.h"

namespace hamilton {

std::string SolveOptions::Check() const {
  const std::string ik_problem = ik.Check();
  if (!ik_problem.empty()) return ik_problem;
  if (first_frame_max_iterations < 1)
    return "SolveOptions::first_frame_max_iterations must be >= 1";
  return "";
}

std::string SolveSummary::Format() const {
  std::ostringstream out;
  out << std::fixed;
  out << "frames          " << frames << " (" << solved_frames << " solved)\n";
  out << "markers         " << (skeleton_markers - static_cast<int>(unmatched_markers.size()))
      << " of " << skeleton_markers << " skeleton markers matched";
  if (!ignored_labels.empty()) out << ", " << ignored_labels.size() << " unknown labels ignored";
  out << "\n";
  out << std::setprecision(3);
  out << "marker residual " << marker_rmse_mm << " mm RMS (worst frame " << max_frame_marker_rmse_mm
      << " mm)\n";
  out << std::scientific << std::setprecision(3);
  out << "final cost      mean " << mean_final_cost << ", max " << max_final_cost << " m^2\n";
  out << std::fixed << std::setprecision(2);
  const int max_iterations =
      iterations.empty() ? 0 : *std::max_element(iterations.begin(), iterations.end());
  out << "iterations      mean " << mean_iterations << ", max " << max_iterations << "\n";
  out << "time            " << std::setprecision(3) << solve_time_s << " s, "
      << std::setprecision(1) << fps << " frames/s (CPU " << std::setprecision(3) << cpu_time_s
      << " s, " << std::setprecision(1) << cpu_fps << " frames/s on one core)\n";
  return out.str();
}

std::vector<int> MatchMarkers(const Skeleton& skeleton, const MarkerTrajectories& trajectories) {
  std::vector<int> match(trajectories.labels.size(), -1);
  for (size_t i = 0; i < trajectories.labels.size(); ++i)
    if (const std::optional<int> m = skeleton.FindMarker(trajectories.labels[i])) match[i] = *m;
  return match;
}

void KeepHemisphere(std::vector<SkeletonPose>& poses) {
  for (size_t f = 0; f < poses.size(); ++f) {
    for (size_t s = 0; s < poses[f].rotations.size(); ++s) {
      Eigen::Quaterniond& q = poses[f].rotations[s];
      const double dot = f == 0 ? q.w() : q.coeffs().dot(poses[f - 1].rotations[s].coeffs());
      if (dot < 0.0) q.coeffs() = -q.coeffs();
    }
  }
}

namespace {

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Constant-velocity extrapolation of two consecutive poses.
SkeletonPose Extrapolate(const SkeletonPose& before, const SkeletonPose& last) {
  SkeletonPose next = last;
  next.root_translation = 2.0 * last.root_translation - before.root_translation;
  for (size_t s = 0; s < last.rotations.size(); ++s)
    next.rotations[s] =
        (last.rotations[s] * (before.rotations[s].conjugate() * last.rotations[s])).normalized();
  return next;
}

// The observations of `frame` in skeleton marker order (NaN where missing or unmatched).
void FrameObservations(const MarkerTrajectories& trajectories, const std::vector<int>& match,
                       int frame, std::vector<Eigen::Vector3d>& observed) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::fill(observed.begin(), observed.end(), Eigen::Vector3d(nan, nan, nan));
  for (int i = 0; i < trajectories.num_markers(); ++i) {
    if (match[i] < 0 || !trajectories.Valid(frame, i)) continue;
    observed[match[i]] = trajectories.At(frame, i);
  }
}

void Summarise(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
               const std::vector<int>& match, TakeSolution& solution) {
  SolveSummary& summary = solution.summary;
  summary.frames = trajectories.num_frames;
  summary.skeleton_markers = static_cast<int>(skeleton.markers.size());
  std::vector<bool> matched(skeleton.markers.size(), false);
  for (size_t i = 0; i < match.size(); ++i) {
    if (match[i] >= 0)
      matched[match[i]] = true;
    else
      summary.ignored_labels.push_back(trajectories.labels[i]);
  }
  for (size_t m = 0; m < skeleton.markers.size(); ++m)
    if (!matched[m]) summary.unmatched_markers.push_back(skeleton.markers[m].name);

  double cost_sum = 0.0, sq_sum = 0.0, iteration_sum = 0.0;
  long samples = 0;
  for (const IkFrameSummary& frame : solution.frames) {
    summary.iterations.push_back(frame.iterations);
    iteration_sum += frame.iterations;
    if (!frame.solved) continue;
    ++summary.solved_frames;
    cost_sum += frame.final_cost;
    summary.max_final_cost = std::max(summary.max_final_cost, frame.final_cost);
    sq_sum += frame.marker_rmse_m * frame.marker_rmse_m * frame.visible_markers;
    samples += frame.visible_markers;
    summary.max_frame_marker_rmse_mm =
        std::max(summary.max_frame_marker_rmse_mm, 1e3 * frame.marker_rmse_m);
  }
  if (summary.solved_frames > 0) summary.mean_final_cost = cost_sum / summary.solved_frames;
  if (samples > 0) summary.marker_rmse_mm = 1e3 * std::sqrt(sq_sum / samples);
  if (summary.frames > 0) summary.mean_iterations = iteration_sum / summary.frames;
}

}  // namespace

TakeSolution SolveTake(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
                       const SolveOptions& options, const SolveProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();

  const std::vector<int> match = MatchMarkers(skeleton, trajectories);
  IkProblem ik(skeleton, options.ik);
  TakeSolution solution;
  solution.poses.resize(trajectories.num_frames);
  solution.frames.resize(trajectories.num_frames);
  std::vector<Eigen::Vector3d> observed(skeleton.markers.size());
  int first_solved = -1;
  for (int f = 0; f < trajectories.num_frames; ++f) {
    FrameObservations(trajectories, match, f, observed);
    IkFrameSummary& frame = solution.frames[f];
    SkeletonPose& pose = solution.poses[f];
    bool predicted = false;
    if (first_solved < 0) {
      pose = InitialPose(skeleton, observed);
      frame = ik.Solve(observed, pose, options.first_frame_max_iterations);
    } else {
      predicted = options.extrapolate_warm_start && f >= 2 && solution.frames[f - 1].solved &&
                  solution.frames[f - 2].solved;
      pose = predicted ? Extrapolate(solution.poses[f - 2], solution.poses[f - 1])
                       : solution.poses[f - 1];
      frame = ik.Solve(observed, pose);
    }
    for (int r = 0; r < options.restart_refinements && frame.solved && !predicted; ++r) {
      const int iterations = frame.iterations;
      frame = ik.Solve(observed, pose, options.first_frame_max_iterations);
      frame.iterations += iterations;
    }
    if (frame.solved && first_solved < 0) first_solved = f;
    if (!frame.solved && f > 0 && first_solved >= 0) pose = solution.poses[f - 1];  // hold
    if (progress) progress(f + 1, trajectories.num_frames);
  }
  for (int f = 0; f < first_solved; ++f) solution.poses[f] = solution.poses[first_solved];
  KeepHemisphere(solution.poses);

  solution.summary.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  solution.summary.cpu_time_s = ThreadCpuSeconds() - cpu_start;
  Summarise(skeleton, trajectories, match, solution);
  if (solution.summary.solve_time_s > 0.0)
    solution.summary.fps = trajectories.num_frames / solution.summary.solve_time_s;
  if (solution.summary.cpu_time_s > 0.0)
    solution.summary.cpu_fps = trajectories.num_frames / solution.summary.cpu_time_s;
  return solution;
}

}  // namespace hamilton
