#include "solve/solve_session.h"

#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/markers_io.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "core/subjects.h"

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

namespace {

// Solves the columns of the session's markers that `prefix` selects (nullopt: all) with the
// skeleton at skeleton_path; writes joints.csv and motion.bvh into out_dir.
SolveSessionSummary SolveInto(const std::filesystem::path& dir,
                              const std::filesystem::path& skeleton_path,
                              const std::optional<std::string>& prefix,
                              const std::filesystem::path& out_dir,
                              const SolveSessionOptions& options, const SolveProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  CheckInput(std::filesystem::exists(skeleton_path), skeleton_path.string(), "",
             "the session has no " + skeleton_path.filename().string());
  const Skeleton skeleton = ReadSkeletonToml(skeleton_path);

  SolveSessionSummary summary;
  summary.markers_path = SessionMarkersPath(dir);
  MarkerTrajectories trajectories = ReadMarkerTrajectories(summary.markers_path);
  if (prefix) trajectories = SelectSubjectUnprefixed(trajectories, *prefix);
  CheckInput(trajectories.num_frames > 0, summary.markers_path.string(), "", "no frames");
  CheckInput(trajectories.rate_hz > 0.0, summary.markers_path.string(), "",
             "the frame rate must be positive");

  TakeSolution solution = SolveTake(skeleton, trajectories, options.solve, progress);
  summary.solve = solution.summary;
  CheckInput(summary.solve.solved_frames > 0, summary.markers_path.string(), "",
             "no frame has enough markers matching " + skeleton_path.filename().string() +
                 "'s labels to solve (" + std::to_string(summary.solve.unmatched_markers.size()) +
                 " of " + std::to_string(skeleton.markers.size()) +
                 " skeleton markers have no trajectory)");

  std::filesystem::create_directories(out_dir);
  JointsTake take;
  for (const Segment& s : skeleton.segments) take.segments.push_back(s.name);
  take.poses = solution.poses;
  summary.joints_path = out_dir / "joints.csv";
  WriteJointsCsv(summary.joints_path, take);
  if (options.write_bvh) {
    summary.bvh_path = out_dir / "motion.bvh";
    WriteBvh(summary.bvh_path,
             MakeBvhMotion(skeleton, solution.poses, trajectories.rate_hz, options.bvh));
  }
  return summary;
}

}  // namespace

SolveSessionSummary SolveSession(const std::filesystem::path& dir,
                                 const SolveSessionOptions& options,
                                 const SolveProgress& progress) {
  const SessionPaths paths(dir);
  return SolveInto(dir, paths.skeleton_toml(), std::nullopt, paths.results(), options, progress);
}

SolveSessionSummary SolveSessionSubject(const std::filesystem::path& dir,
                                        const std::filesystem::path& skeleton_path,
                                        const std::string& prefix,
                                        const std::filesystem::path& out_dir,
                                        const SolveSessionOptions& options,
                                        const SolveProgress& progress) {
  return SolveInto(dir, skeleton_path, prefix, out_dir, options, progress);
}

}  // namespace hamilton
