#include "solve/solve_session.h"

#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/markers_io.h"
#include "core/io/text_io.h"
#include "core/session.h"

namespace hamilton {

std::string SolveSessionOptions::Check() const {
  const std::string solve_problem = solve.Check();
  if (!solve_problem.empty()) return solve_problem;
  return bvh.Check();
}

std::filesystem::path SessionMarkersPath(const std::filesystem::path& dir) {
  const SessionPaths paths(dir);
  const std::filesystem::path markers = paths.markers();
  if (std::filesystem::exists(markers)) return markers;
  throw InputError(paths.markers_c3d().string(), "",
                   "no labelled markers to solve (neither results/markers.c3d nor "
                   "results/markers.trc exists; run `hamilton reconstruct` first)");
}

SolveSessionSummary SolveSession(const std::filesystem::path& dir,
                                 const SolveSessionOptions& options,
                                 const SolveProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const SessionPaths paths(dir);
  const std::filesystem::path skeleton_path = paths.skeleton_toml();
  CheckInput(std::filesystem::exists(skeleton_path), skeleton_path.string(), "",
             "the session has no skeleton.toml");
  const Skeleton skeleton = ReadSkeletonToml(skeleton_path);

  SolveSessionSummary summary;
  summary.markers_path = SessionMarkersPath(dir);
  const MarkerTrajectories trajectories = ReadMarkerTrajectories(summary.markers_path);
  CheckInput(trajectories.num_frames > 0, summary.markers_path.string(), "", "no frames");
  CheckInput(trajectories.rate_hz > 0.0, summary.markers_path.string(), "",
             "the frame rate must be positive");

  TakeSolution solution = SolveTake(skeleton, trajectories, options.solve, progress);
  summary.solve = solution.summary;
  CheckInput(summary.solve.solved_frames > 0, summary.markers_path.string(), "",
             "no frame has enough markers matching skeleton.toml's labels to solve (" +
                 std::to_string(summary.solve.unmatched_markers.size()) + " of " +
                 std::to_string(skeleton.markers.size()) + " skeleton markers have no trajectory)");

  std::filesystem::create_directories(paths.results());
  JointsTake take;
  for (const Segment& s : skeleton.segments) take.segments.push_back(s.name);
  take.poses = solution.poses;
  summary.joints_path = paths.results() / "joints.csv";
  WriteJointsCsv(summary.joints_path, take);
  if (options.write_bvh) {
    summary.bvh_path = paths.results() / "motion.bvh";
    WriteBvh(summary.bvh_path,
             MakeBvhMotion(skeleton, solution.poses, trajectories.rate_hz, options.bvh));
  }
  return summary;
}

}  // namespace hamilton
