#pragma once
// The IK of a take fed a chunk of frames at a time (docs/streaming.md): what SolveTake
// (solve/solve_take.h) does over a whole take, with the state that crosses a chunk boundary kept
// between calls (the two last solved poses for the warm start and its extrapolation, whether they
// were solved, the last pose written for the quaternion hemisphere, the summary's running sums).
// Fed the frames of a take in any chunks, it gives the same poses, bit for bit, as SolveTake.
//
// Bounded memory: a chunk's poses come out with the chunk, except the frames before the first
// solvable frame, which take that frame's pose and so are held until it comes (their count and
// their unsolved poses, for a take where no frame is ever solvable).

#include <string>
#include <vector>

#include "core/skeleton.h"
#include "core/trajectories.h"
#include "solve/ik_problem.h"
#include "solve/solve_take.h"

namespace hamilton {

class TakeSolver {
 public:
  // `labels`: the trajectories' columns, fixed for the take. `total_frames`: passed to progress
  // (0 when unknown). Throws std::invalid_argument on invalid options or skeleton.
  TakeSolver(const Skeleton& skeleton, const std::vector<std::string>& labels,
             const SolveOptions& options = {}, int total_frames = 0,
             const SolveProgress& progress = {});

  // Solves the frames of `chunk` (the take's next frames, the solver's labels) and appends the
  // poses and frame summaries that are final to *poses and *frames, in frame order.
  void Solve(const MarkerTrajectories& chunk, std::vector<SkeletonPose>* poses,
             std::vector<IkFrameSummary>* frames);
  // Appends the frames still held (a take with no solvable frame) and returns the summary
  // (SolveSummary::iterations left empty: it grows with the take).
  SolveSummary Finish(std::vector<SkeletonPose>* poses, std::vector<IkFrameSummary>* frames);

  const std::vector<int>& match() const { return match_; }

 private:
  void SolveFrame(const MarkerTrajectories& chunk, int f, SkeletonPose& pose,
                  IkFrameSummary& frame);
  void Emit(SkeletonPose pose, const IkFrameSummary& frame, std::vector<SkeletonPose>* poses,
            std::vector<IkFrameSummary>* frames);
  void Accumulate(const IkFrameSummary& frame);

  const Skeleton& skeleton_;
  SolveOptions options_;
  IkProblem ik_;
  std::vector<int> match_;
  int total_frames_;
  SolveProgress progress_;
  std::vector<Eigen::Vector3d> observed_;
  SolveSummary summary_;

  int frames_done_ = 0;
  bool any_solved_ = false;
  // The two last frames' poses as solved (before the hemisphere flip) and whether they were solved.
  SkeletonPose last_, before_last_;
  bool last_solved_ = false, before_last_solved_ = false;
  // The frames before the first solved one (held: they take its pose).
  std::vector<SkeletonPose> lead_poses_;
  std::vector<IkFrameSummary> lead_frames_;
  // The last pose emitted (after the hemisphere flip).
  SkeletonPose emitted_;
  bool has_emitted_ = false;

  double cost_sum_ = 0.0, sq_sum_ = 0.0, iteration_sum_ = 0.0;
  long samples_ = 0;
  double wall_s_ = 0.0, cpu_s_ = 0.0;
};

// Flips the quaternions of `pose` into the hemisphere of `previous`'s (q . q_previous >= 0), or,
// when previous is null (the first frame), to w >= 0.
void KeepHemisphereOf(const SkeletonPose* previous, SkeletonPose& pose);

}  // namespace hamilton
