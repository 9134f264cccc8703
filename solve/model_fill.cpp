#include "solve/model_fill.h"

#include "core/error.h"
#include "core/io/text_io.h"
#include "solve/cgm1_ik.h"
#include "solve/cgm1_skeleton_toml.h"
#include "solve/marker_frame.h"
#include "solve/model_reader.h"

namespace hamilton {

std::string ModelFillOptions::Check() const { return solve.Check(); }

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

}  // namespace

ModelPositions SolveModelPositions(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
                                   const ModelFillOptions& options, const SolveProgress& progress) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const std::vector<int> match = MatchMarkers(skeleton, trajectories);
  const TakeSolution solution = SolveTake(skeleton, trajectories, options.solve, progress);
  ModelPositions out;
  out.positions = PositionsOf(skeleton, trajectories, match, solution);
  out.solve = solution.summary;
  for (int m : match) out.model_markers += m >= 0 ? 1 : 0;
  return out;
}

ModelPositions SolveModelPositions(const std::filesystem::path& skeleton_toml,
                                   const MarkerTrajectories& trajectories,
                                   const SolveProgress& progress) {
  if (!SkeletonModelName(skeleton_toml))
    return SolveModelPositions(ReadSkeletonToml(skeleton_toml), trajectories, {}, progress);
  const Cgm1SkeletonFile subject = ReadCgm1SkeletonToml(skeleton_toml);
  CheckInput(!subject.rigid.skeleton.segments.empty(), skeleton_toml.string(), "[[segment]]",
             "no rigid skeleton to fill gaps from: calibrate the subject again (hamilton "
             "calibrate-subject)");
  ModelFillOptions options;
  options.solve = Cgm1IkSolveOptions();
  options.solve.ik.joint_limits = Cgm1JointLimits(LoadModel(subject.model), subject.rigid);
  MarkerTrajectories bare = trajectories;  // labels without their subject prefix
  for (std::string& label : bare.labels) label = std::string(BareMarkerLabel(label));
  ModelPositions out = SolveModelPositions(subject.rigid.skeleton, bare, options, progress);
  out.positions.labels = trajectories.labels;
  return out;
}

}  // namespace hamilton
