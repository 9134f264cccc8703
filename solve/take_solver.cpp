#include "solve/take_solver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

#include "core/error.h"
#include "solve/initial_pose.h"

namespace hamilton {

void KeepHemisphereOf(const SkeletonPose* previous, SkeletonPose& pose) {
  for (size_t s = 0; s < pose.rotations.size(); ++s) {
    Eigen::Quaterniond& q = pose.rotations[s];
    const double dot =
        previous == nullptr ? q.w() : q.coeffs().dot(previous->rotations[s].coeffs());
    if (dot < 0.0) q.coeffs() = -q.coeffs();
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

// options.ik, once options are known to be valid (std::invalid_argument otherwise).
const IkOptions& CheckedIkOptions(const SolveOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  return options.ik;
}

// The skeleton markers without a trajectory and the labels the skeleton does not know.
void MatchSummary(const Skeleton& skeleton, const std::vector<std::string>& labels,
                  const std::vector<int>& match, SolveSummary& summary) {
  summary.skeleton_markers = static_cast<int>(skeleton.markers.size());
  std::vector<bool> matched(skeleton.markers.size(), false);
  for (size_t i = 0; i < match.size(); ++i) {
    if (match[i] >= 0)
      matched[match[i]] = true;
    else
      summary.ignored_labels.push_back(labels[i]);
  }
  for (size_t m = 0; m < skeleton.markers.size(); ++m)
    if (!matched[m]) summary.unmatched_markers.push_back(skeleton.markers[m].name);
}

}  // namespace

TakeSolver::TakeSolver(const Skeleton& skeleton, const std::vector<std::string>& labels,
                       const SolveOptions& options, int total_frames, const SolveProgress& progress)
    : skeleton_(skeleton),
      options_(options),
      ik_(skeleton, CheckedIkOptions(options)),
      total_frames_(total_frames),
      progress_(progress),
      observed_(skeleton.markers.size()) {
  MarkerTrajectories shape;
  shape.labels = labels;
  match_ = MatchMarkers(skeleton, shape);
  MatchSummary(skeleton, labels, match_, summary_);
}

void TakeSolver::SolveFrame(const MarkerTrajectories& chunk, int f, SkeletonPose& pose,
                            IkFrameSummary& frame) {
  FrameObservations(chunk, match_, f, observed_);
  bool predicted = false;
  if (!any_solved_) {
    pose = InitialPose(skeleton_, observed_);
    frame = ik_.Solve(observed_, pose, options_.first_frame_max_iterations);
  } else {
    predicted = options_.extrapolate_warm_start && last_solved_ && before_last_solved_;
    pose = predicted ? Extrapolate(before_last_, last_) : last_;
    frame = ik_.Solve(observed_, pose);
  }
  for (int r = 0; r < options_.restart_refinements && frame.solved && !predicted; ++r) {
    const int iterations = frame.iterations;
    frame = ik_.Solve(observed_, pose, options_.first_frame_max_iterations);
    frame.iterations += iterations;
  }
  if (!frame.solved && any_solved_) pose = last_;  // hold the previous pose
}

void TakeSolver::Solve(const MarkerTrajectories& chunk, std::vector<SkeletonPose>* poses,
                       std::vector<IkFrameSummary>* frames) {
  CheckArgument(chunk.num_markers() == static_cast<int>(match_.size()),
                "TakeSolver: the chunk's columns differ from the take's");
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = ThreadCpuSeconds();
  for (int f = 0; f < chunk.num_frames; ++f) {
    SkeletonPose pose;
    IkFrameSummary frame;
    SolveFrame(chunk, f, pose, frame);
    before_last_ = std::move(last_);
    before_last_solved_ = last_solved_;
    last_ = pose;
    last_solved_ = frame.solved;
    if (!any_solved_ && !frame.solved) {
      lead_poses_.push_back(std::move(pose));
      lead_frames_.push_back(frame);
    } else {
      if (!any_solved_) {  // the first solved frame: the frames before it take its pose
        for (const IkFrameSummary& lead : lead_frames_) Emit(pose, lead, poses, frames);
        lead_poses_.clear();
        lead_frames_.clear();
      }
      any_solved_ = true;
      Emit(std::move(pose), frame, poses, frames);
    }
    ++frames_done_;
    if (progress_) progress_(frames_done_, total_frames_);
  }
  wall_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  cpu_s_ += ThreadCpuSeconds() - cpu_start;
}

void TakeSolver::Emit(SkeletonPose pose, const IkFrameSummary& frame,
                      std::vector<SkeletonPose>* poses, std::vector<IkFrameSummary>* frames) {
  KeepHemisphereOf(has_emitted_ ? &emitted_ : nullptr, pose);
  emitted_ = pose;
  has_emitted_ = true;
  Accumulate(frame);
  poses->push_back(std::move(pose));
  frames->push_back(frame);
}

void TakeSolver::Accumulate(const IkFrameSummary& frame) {
  SolveSummary& summary = summary_;
  ++summary.frames;
  iteration_sum_ += frame.iterations;
  summary.max_iterations = std::max(summary.max_iterations, frame.iterations);
  if (!frame.solved) return;
  ++summary.solved_frames;
  cost_sum_ += frame.final_cost;
  summary.max_final_cost = std::max(summary.max_final_cost, frame.final_cost);
  sq_sum_ += frame.marker_rmse_m * frame.marker_rmse_m * frame.visible_markers;
  samples_ += frame.visible_markers;
  summary.max_frame_marker_rmse_mm =
      std::max(summary.max_frame_marker_rmse_mm, 1e3 * frame.marker_rmse_m);
}

SolveSummary TakeSolver::Finish(std::vector<SkeletonPose>* poses,
                                std::vector<IkFrameSummary>* frames) {
  for (size_t i = 0; i < lead_frames_.size(); ++i)
    Emit(lead_poses_[i], lead_frames_[i], poses, frames);
  lead_poses_.clear();
  lead_frames_.clear();
  SolveSummary summary = summary_;
  if (summary.solved_frames > 0) summary.mean_final_cost = cost_sum_ / summary.solved_frames;
  if (samples_ > 0) summary.marker_rmse_mm = 1e3 * std::sqrt(sq_sum_ / samples_);
  if (summary.frames > 0) summary.mean_iterations = iteration_sum_ / summary.frames;
  summary.solve_time_s = wall_s_;
  summary.cpu_time_s = cpu_s_;
  if (wall_s_ > 0.0) summary.fps = summary.frames / wall_s_;
  if (cpu_s_ > 0.0) summary.cpu_fps = summary.frames / cpu_s_;
  return summary;
}

}  // namespace hamilton
