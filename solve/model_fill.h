#pragma once
// The model step of gap filling (FillMethod::kModel, reconstruct/gap_fill.h): where a solved
// skeleton puts every labelled marker in every frame. The take is solved with the dense IK of
// solve/solve_take.h (its warm start from the previous frames, its priors and joint limits) from
// the samples the trajectories hold, so a gapped marker is absent from the frames of its gap and
// the pose there comes from the other markers; each marker's model position is then
// MarkerPositions(skeleton, pose) (core/skeleton.h). At the measured samples that end a gap, the
// frame is solved once more without that marker, so that the model there is what it is inside
// the gap (the pose not pulled toward the marker); reconstruct's FillGaps blends the model onto
// the measured samples at both ends of each gap. Nothing here is a fill itself: app/ hands these
// positions to FillGaps (reconstruct must not include solve).

#include <filesystem>
#include <string>
#include <vector>

#include "core/skeleton.h"
#include "core/trajectories.h"
#include "solve/solve_take.h"

namespace hamilton {

struct ModelFillOptions {
  SolveOptions solve;  // the IK of the take (hamilton solve's defaults)
  // The samples within this long of a gap's end (seconds; at least the end itself) are solved
  // again without the marker, so that the offset between measured and model position has its
  // rate there (GapFillOptions::model_rate_window_s, which should not exceed it).
  double refit_window_s = 0.0;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct ModelPositions {
  // The trajectories' labels and frames (first_frame, rate_hz): each marker's model position in
  // metres, with residual 0 (a model value, not a measurement); missing where the skeleton has no
  // marker of that label or the frame was not solved (fewer than IkOptions::min_visible_markers).
  MarkerTrajectories positions;
  SolveSummary solve;     // the IK of the take
  int model_markers = 0;  // trajectories whose label the skeleton knows
  // The skeleton solved (labels without a subject prefix) and world_from_segment of every segment
  // in every frame of the take (empty where the frame was not solved): where a hidden segment's
  // joint centre is (its parent's pose) and how the IK held it (reconstruct/segment_return.h).
  Skeleton skeleton;
  std::vector<std::vector<Rigid3d>> segment_poses;
};

// Throws std::invalid_argument for invalid options or skeleton.
ModelPositions SolveModelPositions(const Skeleton& skeleton, const MarkerTrajectories& trajectories,
                                   const ModelFillOptions& options = {},
                                   const SolveProgress& progress = {});

// From a skeleton.toml: a plain skeleton (as `hamilton solve DIR` reads it), or a calibrated
// subject of a model (docs/models.md), whose rigid skeleton of the static pose is solved with the
// model's joint limits (solve/cgm1_ik.h), labels matched without their subject prefix. InputError
// naming the file for an unreadable skeleton or a calibrated subject without its rigid skeleton.
// refit_window_s: ModelFillOptions::refit_window_s.
ModelPositions SolveModelPositions(const std::filesystem::path& skeleton_toml,
                                   const MarkerTrajectories& trajectories,
                                   const SolveProgress& progress = {}, double refit_window_s = 0.0);

}  // namespace hamilton
