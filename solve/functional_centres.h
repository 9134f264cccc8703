#pragma once
// Joint centres from functional trials: for every point of method `score` in a model (a hip, say),
// the parent's and the child's rigid motion in each frame of the trials, fitted to their markers
// (core/rigid_fit.h), and SCoRE (solve/score_joint_centre.h) for the centre, expressed in the
// parent segment's anatomical frame at the static pose, where calibration places it.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/rigid3.h"
#include "core/trajectories.h"
#include "solve/cgm1_subject.h"
#include "solve/marker_frame.h"
#include "solve/model.h"
#include "solve/score_joint_centre.h"

namespace hamilton {

struct FunctionalTrial {
  std::string file;  // named in errors and in the summary
  MarkerTrajectories markers;
};

// One score point as calibration built it.
struct FunctionalCentreSummary {
  std::string point, parent, child;
  bool functional = false;  // false: built by its fallback (no functional trial was given)
  bool hinge = false;       // the model's `hinge`: ScoreHingeCentre (a knee)
  // A hinge whose trials do not flex it keeps its fallback: why (empty otherwise).
  std::string not_functional_because;
  std::string fallback;  // the fallback's method, e.g. "davis"
  ScoreSummary score;    // when functional
  // How far, at the static pose, the SCoRE centre is from where the fallback puts it, mm; NaN
  // when the fallback could not be built there.
  double from_fallback_mm = 0.0;
  std::vector<std::string> parent_markers, child_markers;  // the markers the motion came from
};

// The segment's motion in each frame of `trial`: the rigid transform carrying the `reference`
// positions of `markers` onto that frame's (the reference's frame to the world), nullopt where
// fewer than three of them are valid or they are collinear.
std::vector<std::optional<Rigid3d>> SegmentMotion(const MarkerTrajectories& trial,
                                                  const MarkerIndex& index,
                                                  const std::vector<std::string>& markers,
                                                  const PointSet& reference);

// The markers a score point's segment moves with: the point's list when it gives one, else the
// segment's markers in the model.
std::vector<std::string> ScoreMarkers(const Model& model, const ModelPoint& point, bool parent);

// SCoRE for every score point of `model` over all `trials` together. `static_means` are the static
// trial's mean marker positions (the parent's reference, so that the centre comes out in the static
// pose), `subject` its resolved measurements (to build the parent's anatomical frame there).
// Returns the centres by point name (parent anatomical frame, metres) in `centres` and one summary
// per score point. InputError naming the trials when a segment lacks three markers in them, or
// when their motion is too small (options) to fix the centre; a hinge point (a knee) with too
// little flexion keeps its fallback instead, and its summary says why. Points are found in the
// model's order, each in the static pose built with the centres found before it.
std::vector<FunctionalCentreSummary> FindFunctionalCentres(
    const Model& model, const Cgm1Subject& subject, const PointSet& static_means,
    const std::vector<FunctionalTrial>& trials, const ScoreOptions& options,
    std::map<std::string, Eigen::Vector3d>* centres);

// What the summary says about each score point: "LHJC: SCoRE from ... (residual ...)" or
// "LHJC: davis (no functional trial)", one line each.
std::string FormatFunctionalCentres(const std::vector<FunctionalCentreSummary>& summaries);

}  // namespace hamilton
