#include "solve/solve_take.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/error.h"
#include "solve/take_solver.h"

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
  for (size_t f = 0; f < poses.size(); ++f)
    KeepHemisphereOf(f == 0 ? nullptr : &poses[f - 1], poses[f]);
}

TakeSolution SolveTake(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
                       const SolveOptions& options, const SolveProgress& progress) {
  TakeSolver solver(skeleton, trajectories.labels, options, trajectories.num_frames, progress);
  TakeSolution solution;
  solution.poses.reserve(trajectories.num_frames);
  solution.frames.reserve(trajectories.num_frames);
  solver.Solve(trajectories, &solution.poses, &solution.frames);
  solution.summary = solver.Finish(&solution.poses, &solution.frames);
  for (const IkFrameSummary& frame : solution.frames)
    solution.summary.iterations.push_back(frame.iterations);
  return solution;
}

}  // namespace hamilton
