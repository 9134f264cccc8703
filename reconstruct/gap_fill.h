#pragma once
// Gap filling as Vicon Nexus, QTM and Motive offer it, each filled sample marked as C3D does
// (residual 0, camera mask 0) and each filled run recorded with its method (fills.csv, see
// core/io/fills_csv.h). A gap is a run of missing samples with a valid sample on both sides;
// missing samples before a marker's first or after its last valid sample are never filled (that
// would be extrapolation). The methods (docs/gap_filling.md):
//
//  - spline: a cubic Hermite curve from the position and velocity at each end of the gap, the
//    velocities from a least-squares quadratic through up to `context_frames` valid samples on
//    that side (a straight line through two, zero with one).
//  - quintic: the quintic Hermite curve that also matches the acceleration at each end (a
//    least-squares cubic on each side), C2 at both ends.
//  - pattern: the gap follows a donor marker's movement, d(t) + offset(t), the offset going
//    linearly from its value at the gap's first end to its value at the other. The donor is
//    `donor` when given, else the marker, valid over the whole gap, whose distance to the gapped
//    marker varied least over `selection_frames` valid samples on both sides (the marker that
//    moves most rigidly with it).
//  - rigid: the marker moves with the rigid body of three or more markers of its segment (the
//    groups of `segments`; without groups, the markers whose distance to it stays within
//    `rigid_auto_spread_m` over the selection window). The body's frame in each frame is its
//    Kabsch fit (core/rigid_fit.h) from its shape at the frame before the gap (optionally
//    weighted: rigid_weight_floor_m); the gapped marker's
//    position in that frame goes from its value before the gap to its value after it (linearly,
//    as Vicon Nexus interpolates the local position, or along its rates at both ends:
//    rigid_rate_window_s), carried into the world by each gap frame's body frame. With the peer
//    regression (peer_window_s) the local position is first predicted from the peers' local
//    positions in each gap frame, and only the rest is interpolated so.
//  - model: the gap follows where the solved skeleton puts the marker (the IK pose of each frame,
//    solved without the gapped samples: solve/model_fill.h), plus the offset between the measured
//    and the model position, going linearly from its value at the gap's first end to its value at
//    the other (pattern fill with the model as the donor), so that the filled curve meets the
//    measured samples at both ends; with the peer regression, the offset is first predicted from
//    the peers' offsets to their model positions. The model positions come from the caller
//    (reconstruct does not solve): without them, or where the model does not hold the marker at a,
//    b and every gap frame (a label the skeleton does not know, an unsolved frame), the step cannot
//    fill the gap.
//
// Steps are tried in order for every gap: the first whose max_gap_frames admits the gap and that
// can fill it does; no gap longer than every step's maximum is ever touched. Fills read the
// trajectories as they were given, so the result does not depend on the order of the markers.

#include <string>
#include <vector>

#include "core/io/fills_csv.h"
#include "core/trajectories.h"

namespace hamilton {

enum class FillMethod { kSpline, kQuintic, kPattern, kRigid, kModel };
constexpr int kNumFillMethods = 5;

// "spline", "quintic", "pattern", "rigid", "model": the names of fills.csv and of `hamilton fill
// --method`.
const char* FillMethodName(FillMethod method);
// False for an unknown name.
bool ParseFillMethod(const std::string& name, FillMethod* method);

struct FillStep {
  FillMethod method = FillMethod::kSpline;
  int max_gap_frames = 0;  // longest gap (missing samples) this step fills; > 0
};

struct GapFillOptions {
  // Tried in this order for every gap; empty turns filling off.
  std::vector<FillStep> steps;
  // spline, quintic: valid samples on each side that give the end derivatives.
  int context_frames = 5;
  // pattern and rigid: valid samples on each side over which donors and bodies are chosen.
  int selection_frames = 100;
  // pattern: the donor of every gap (a label); empty: chosen per gap as above.
  std::string donor;
  // rigid: groups of labels that move as one rigid body (labels absent from the take ignored).
  std::vector<std::vector<std::string>> segments;
  // rigid without groups: largest RMS change of a marker's distance to the gapped one, metres.
  double rigid_auto_spread_m = 0.003;
  // rigid: the marker's position in the body frame goes across the gap along the cubic Hermite
  // curve whose end rates are least-squares lines through that position over this long on each
  // side (seconds, rounded to frames), each shrunk toward the straight line's rate by how little
  // it stands out of its samples' noise; 0: the straight line (Nexus' linear interpolation of
  // the local position). The rates follow skin that slides over a segment (a pelvis: 9.3 -> 5.6
  // mm at 0.5 s on a real walk) but extrapolate a slide too far over a whole gait cycle (1 s
  // gaps: worse; docs/gap_filling.md).
  double rigid_rate_window_s = 0.2;
  // rigid: > 0, each body marker weighs 1 / (s^2 + floor^2) in the fit, s the RMS change of its
  // distance to the gapped marker over the selection window (the markers that move most rigidly
  // with it count most), metres; 0: every marker weighs the same. On by default: with the peer
  // regression no cell of the bench is worse than with equal weights by more than 0.01 mm and
  // most are better (docs/gap_filling.md).
  double rigid_weight_floor_m = 0.001;
  // model: the offset to the model interpolated across the gap as the rigid fill's local position
  // (a cubic Hermite curve with rates over this window; 0: linear). The model positions must hold
  // the model without the marker over that window (ModelFillOptions::refit_window_s).
  double model_rate_window_s = 0.0;
  // rigid and model: > 0, the marker's local position (in its body's frame; model: its offset to
  // its model position) is predicted from its peers' (every marker seen throughout the gap, or
  // the markers of its segments: peer_all_markers) by a ridge regression fitted over this long
  // on each side of the gap (seconds), and only the offset between the marker and the
  // prediction is interpolated across the gap: skin that slides over a segment with the posture
  // slides as the rest of the body moves (a walk's pelvis at 0.5 s: 5.6 -> 2.6 mm; 1 s gaps no
  // longer overshoot; docs/gap_filling.md). 0: off (the local position interpolated alone).
  // Chosen on the bench's seed 10 among 0.5, 1 and 2 s.
  double peer_window_s = 1.0;
  // The regression's ridge penalty, a fraction of the peers' mean variance per coordinate; > 0.
  // Chosen on the bench's seed 10 among 0.01, 0.1, 0.3 and 1 (1: no cell of a rigid head or
  // dance materially worse than without peers).
  double peer_ridge = 1.0;
  // The peers: every marker seen at both ends and throughout the gap (true) or only the other
  // markers of the gapped marker's segments (false; the body found without segments for rigid).
  bool peer_all_markers = true;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct GapFillSummary {
  int gaps_filled = 0;
  int samples_filled = 0;
  int gaps_by_method[kNumFillMethods] = {};
  int samples_by_method[kNumFillMethods] = {};
  int gaps_left = 0;             // interior gaps no step filled (too long, or no donor or body)
  std::vector<int> left_frames;  // each such gap's first missing frame (as the fills' frames)
  // Every filled run, frames counted from trajectories.first_frame.
  std::vector<FillRecord> fills;
};

// Fills the gaps of every marker of `trajectories` in place. `model`, for the model step: each
// marker's model position (metres) in every frame, the same labels and frames as the trajectories,
// missing where the model does not hold it; null: the model step fills nothing. Throws
// std::invalid_argument when options.Check() fails, `donor` is not a label of the trajectories or
// `model` does not have their labels and frames.
GapFillSummary FillGaps(MarkerTrajectories* trajectories, const GapFillOptions& options,
                        const MarkerTrajectories* model = nullptr);

}  // namespace hamilton
