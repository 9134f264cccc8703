#include "solve/model_fill.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/io/text_io.h"
#include "solve/cgm1_ik.h"
#include "solve/cgm1_skeleton_toml.h"
#include "solve/ik_problem.h"
#include "solve/marker_frame.h"
#include "solve/model_reader.h"

namespace hamilton {

std::string ModelFillOptions::Check() const {
  if (!(refit_window_s >= 0.0) || !std::isfinite(refit_window_s))
    return "model_fill.refit_window_s must be finite and not negative";
  return solve.Check();
}

namespace {

// The model positions of the matched markers in the solved frames.
MarkerTrajectories PositionsOf(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
                               const std::vector<int>& match, const TakeSolution& solution) {
  MarkerTrajectories out;
  out.rate_hz = trajectories.rate_hz;
  out.first_frame = trajectories.first_frame;
  out.labels = trajectories.labels;
  out.Resize(trajectories.num_frames);
  for (int f = 0; f < trajectories.num_frames; ++f) {
    if (!solution.frames[f].solved) continue;
    const std::vector<Eigen::Vector3d> p = MarkerPositions(skeleton, solution.poses[f]);
    for (int m = 0; m < trajectories.num_markers(); ++m)
      if (match[m] >= 0) out.Set(f, m, p[match[m]], 0.0f);
  }
  return out;
}

// True when marker column m is measured at f and missing within `reach` frames of it: f ends a
// gap or lies within reach - 1 frames of its end.
bool NearAGap(const MarkerTrajectories& t, int f, int m, int reach) {
  if (!t.Valid(f, m)) return false;
  for (int k = 1; k <= reach; ++k)
    if ((f - k >= 0 && !t.Valid(f - k, m)) || (f + k < t.num_frames && !t.Valid(f + k, m)))
      return true;
  return false;
}

// At the frames that end a gap of a marker, its model position from the pose solved without it,
// as inside the gap: with it, the pose leans toward the measured sample by the marker's share of
// the fit, so that the model would jump where the gap begins and ends by as much as the
// marker's misfit (skin motion against a rigid segment: millimetres on real data), which the
// offset blend would carry into the whole gap.
void RefitGapEnds(const Skeleton& skeleton, const MarkerTrajectories& t,
                  const std::vector<int>& match, const TakeSolution& solution,
                  const SolveOptions& options, double refit_window_s, MarkerTrajectories* out) {
  IkProblem ik(skeleton, options.ik);
  const int reach = std::max(
      1, static_cast<int>(std::lround(t.rate_hz > 0.0 ? refit_window_s * t.rate_hz : 0.0)));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector3d> observed(skeleton.markers.size());
  for (int f = 0; f < t.num_frames; ++f) {
    if (!solution.frames[f].solved) continue;
    for (int m = 0; m < t.num_markers(); ++m) {
      if (match[m] < 0 || !NearAGap(t, f, m, reach)) continue;
      std::fill(observed.begin(), observed.end(), Eigen::Vector3d(nan, nan, nan));
      for (int i = 0; i < t.num_markers(); ++i)
        if (i != m && match[i] >= 0 && t.Valid(f, i)) observed[match[i]] = t.At(f, i);
      SkeletonPose pose = solution.poses[f];
      bool solved = true;
      for (int r = 0; r <= options.restart_refinements && solved; ++r)
        solved = ik.Solve(observed, pose, options.first_frame_max_iterations).solved;
      if (solved)
        out->Set(f, m, MarkerPositions(skeleton, pose)[match[m]], 0.0f);
      else
        out->Set(f, m, Eigen::Vector3d(nan, nan, nan), -1.0f);
    }
  }
}

}  // namespace

ModelPositions SolveModelPositions(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
                                   const ModelFillOptions& options, const SolveProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const std::vector<int> match = MatchMarkers(skeleton, trajectories);
  const TakeSolution solution = SolveTake(skeleton, trajectories, options.solve, progress);
  ModelPositions out;
  out.positions = PositionsOf(skeleton, trajectories, match, solution);
  RefitGapEnds(skeleton, trajectories, match, solution, options.solve, options.refit_window_s,
               &out.positions);
  out.solve = solution.summary;
  out.skeleton = skeleton;
  out.segment_poses.resize(trajectories.num_frames);
  for (int f = 0; f < trajectories.num_frames; ++f)
    if (solution.frames[f].solved)
      out.segment_poses[f] = ForwardKinematics(skeleton, solution.poses[f]);
  for (int m : match) out.model_markers += m >= 0 ? 1 : 0;
  return out;
}

ModelPositions SolveModelPositions(const std::filesystem::path& skeleton_toml,
                                   const MarkerTrajectories& trajectories,
                                   const SolveProgress& progress, double refit_window_s) {
  if (!SkeletonModelName(skeleton_toml)) {
    ModelFillOptions options;
    options.refit_window_s = refit_window_s;
    return SolveModelPositions(ReadSkeletonToml(skeleton_toml), trajectories, options, progress);
  }
  const Cgm1SkeletonFile subject = ReadCgm1SkeletonToml(skeleton_toml);
  CheckInput(!subject.rigid.skeleton.segments.empty(), skeleton_toml.string(), "[[segment]]",
             "no rigid skeleton to fill gaps from: calibrate the subject again (hamilton "
             "calibrate-subject)");
  ModelFillOptions options;
  options.refit_window_s = refit_window_s;
  options.solve = Cgm1IkSolveOptions();
  options.solve.ik.joint_limits = Cgm1JointLimits(LoadModel(subject.model), subject.rigid);
  MarkerTrajectories bare = trajectories;  // labels without their subject prefix
  bare.labels = BareMarkerLabels(bare.labels);
  ModelPositions out = SolveModelPositions(subject.rigid.skeleton, bare, options, progress);
  out.positions.labels = trajectories.labels;
  return out;
}

}  // namespace hamilton
