#include "solve/solve_session.h"

#include <algorithm>
#include <optional>
#include "core/error.h"

#include "core/io/bvh_stream.h"
#include "core/io/joints_stream.h"
#include "core/io/marker_stream.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "core/subjects.h"
#include "solve/take_solver.h"

namespace hamilton {

std::string SolveSessionOptions::Check() const {
  if (chunk_frames < 1) return "SolveSessionOptions::chunk_frames must be >= 1";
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

// The writers of a session's results, fed a chunk of solved poses at a time.
class ResultWriters {
 public:
  ResultWriters(const Skeleton& skeleton, double rate_hz, const std::filesystem::path& out_dir,
                const SolveSessionOptions& options, SolveSessionSummary& summary)
      : skeleton_(skeleton),
        rate_hz_(rate_hz),
        bvh_options_(options.bvh),
        joints_(out_dir / "joints.csv", SegmentNames(skeleton)) {
    summary.joints_path = out_dir / "joints.csv";
    if (!options.write_bvh) return;
    summary.bvh_path = out_dir / "motion.bvh";
    bvh_.emplace(summary.bvh_path, MakeBvhMotion(skeleton, {}, rate_hz, bvh_options_));
  }
  void Append(const std::vector<SkeletonPose>& poses) {
    joints_.Append(poses);
    if (bvh_) bvh_->Append(MakeBvhMotion(skeleton_, poses, rate_hz_, bvh_options_));
  }
  void Finish() {
    joints_.Finish();
    if (bvh_) bvh_->Finish();
  }

 private:
  static std::vector<std::string> SegmentNames(const Skeleton& skeleton) {
    std::vector<std::string> names;
    for (const Segment& s : skeleton.segments) names.push_back(s.name);
    return names;
  }

  const Skeleton& skeleton_;
  double rate_hz_;
  BvhExportOptions bvh_options_;
  JointsCsvStreamWriter joints_;
  std::optional<BvhStreamWriter> bvh_;
};

// Solves the columns of the session's markers that `prefix` selects (nullopt: all) with the
// skeleton at skeleton_path, options.chunk_frames frames at a time (TakeSolver carries the warm
// start across chunks); writes joints.csv and motion.bvh into out_dir as the chunks are solved.
// Nothing is renamed over the targets before the whole take is solved and checked.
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
  MarkerStreamReader reader(summary.markers_path);
  const auto next_chunk = [&] {
    MarkerTrajectories chunk = reader.Read(options.chunk_frames);
    return prefix ? SelectSubjectUnprefixed(chunk, *prefix) : chunk;
  };
  MarkerTrajectories chunk = next_chunk();
  CheckInput(chunk.num_frames > 0, summary.markers_path.string(), "", "no frames");
  CheckInput(chunk.rate_hz > 0.0, summary.markers_path.string(), "",
             "the frame rate must be positive");

  TakeSolver solver(skeleton, chunk.labels, options.solve, std::max(reader.num_frames(), 0),
                    progress);
  ResultWriters writers(skeleton, chunk.rate_hz, out_dir, options, summary);
  std::vector<SkeletonPose> poses;
  std::vector<IkFrameSummary> frames;
  for (; chunk.num_frames > 0; chunk = next_chunk()) {
    solver.Solve(chunk, &poses, &frames);
    writers.Append(poses);
    poses.clear();
    frames.clear();
  }
  summary.solve = solver.Finish(&poses, &frames);
  writers.Append(poses);
  CheckInput(summary.solve.solved_frames > 0, summary.markers_path.string(), "",
             "no frame has enough markers matching " + skeleton_path.filename().string() +
                 "'s labels to solve (" + std::to_string(summary.solve.unmatched_markers.size()) +
                 " of " + std::to_string(skeleton.markers.size()) +
                 " skeleton markers have no trajectory)");
  writers.Finish();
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
