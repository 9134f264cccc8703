#pragma once
// Inverse kinematics over a whole take: labelled marker trajectories in, one skeleton pose per
// frame out. Markers are matched to the skeleton by label (labels the skeleton does not know, and
// unlabelled trajectories, are ignored). The first solvable frame starts from rigid fits of the
// segments' markers (solve/initial_pose.h) and is solved with more iterations; every later frame is
// warm-started from the previous one. Quaternions are kept in the hemisphere of their predecessor
// (q_t . q_{t-1} >= 0).

#include <functional>
#include <string>
#include <vector>

#include "core/skeleton.h"
#include "core/trajectories.h"
#include "solve/ik_problem.h"

namespace hamilton {

struct SolveOptions {
  IkOptions ik;
  // Iterations for the first solved frame, which starts from the rigid-fit initial pose rather
  // than from a solved previous frame.
  int first_frame_max_iterations = 200;
  // A frame whose warm start is not a prediction (the first frame's rigid-fit guess; the second
  // frame and the first after a gap, which start from the last solved pose) starts farther from
  // the solution, and the temporal prior pulls toward that start. Such frames are re-solved this
  // many times with the prior moved to the last solution, which removes most of that bias.
  int restart_refinements = 2;
  // Warm start (and prior target) of a frame whose two predecessors were solved: their constant-
  // velocity extrapolation, q_t = q_{t-1} (q_{t-2}^* q_{t-1}) per joint and likewise for the root
  // translation, rather than the previous pose. It starts the solver a frame's acceleration away
  // from the solution instead of a frame's velocity, so fewer iterations and less prior bias.
  bool extrapolate_warm_start = true;

  // Empty when valid, else what is wrong.
  std::string Check() const;
};

struct SolveSummary {
  int frames = 0;
  int solved_frames = 0;  // frames with at least IkOptions::min_visible_markers markers
  int skeleton_markers = 0;
  std::vector<std::string> unmatched_markers;  // skeleton markers with no trajectory
  std::vector<std::string> ignored_labels;     // trajectories the skeleton does not know
  // Ceres's final cost per frame, 1/2 sum rho(|r|^2), m^2, over solved frames.
  double mean_final_cost = 0.0;
  double max_final_cost = 0.0;
  // RMS distance between solved and observed markers over every visible sample of the solved
  // frames, millimetres; and the worst frame's RMS.
  double marker_rmse_mm = 0.0;
  double max_frame_marker_rmse_mm = 0.0;
  std::vector<int> iterations;  // per frame (0 for unsolved frames); SolveTake only
  int max_iterations = 0;
  double mean_iterations = 0.0;
  double solve_time_s = 0.0;  // wall-clock time of the IK, file I/O excluded
  double fps = 0.0;           // frames / solve_time_s
  // CPU time of the solving thread (the solve is single-threaded): the figure that does not depend
  // on what else the machine runs.
  double cpu_time_s = 0.0;
  double cpu_fps = 0.0;  // frames / cpu_time_s

  // A few lines for people (the `hamilton solve` output).
  std::string Format() const;
};

struct TakeSolution {
  std::vector<SkeletonPose> poses;  // one per frame of the trajectories
  std::vector<IkFrameSummary> frames;
  SolveSummary summary;
};

// Called after each frame with (frames done, frames in all).
using SolveProgress = std::function<void(int, int)>;

// Throws std::invalid_argument on invalid options or skeleton. Frames before the first solvable
// one are given that frame's pose; frames with too few markers later keep the previous pose.
TakeSolution SolveTake(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
                       const SolveOptions& options = {}, const SolveProgress& progress = {});

// For each trajectory index, the skeleton marker of the same label, or -1.
std::vector<int> MatchMarkers(const Skeleton& skeleton, const MarkerTrajectories& trajectories);

// Flips quaternions so that each lies in the hemisphere of the previous frame's:
// q_t . q_{t-1} >= 0 for every segment (and q_0.w >= 0 at the first frame).
void KeepHemisphere(std::vector<SkeletonPose>& poses);

}  // namespace hamilton
