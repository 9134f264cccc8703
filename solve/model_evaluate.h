#pragma once
// Evaluating a model on one frame: every point and segment frame its markers allow, in the
// model's dependency order; what lacks an input is left out (and so is what depends on it).

#include <map>
#include <optional>
#include <string>

#include "solve/cgm1_subject.h"
#include "solve/marker_frame.h"
#include "solve/model.h"
#include "solve/pig_geometry.h"

namespace hamilton {

using SegmentFrames = std::map<std::string, SegmentFrame>;

// Adds the model's points to `points`; returns the segment frames. Measurements and static offsets
// come from `subject`.
SegmentFrames EvaluateModel(const Model& model, const Cgm1Subject& subject, PointSet* points);

// One segment's frame from `points` and the frames built so far (nullopt when an input is
// missing), as EvaluateModel builds it.
std::optional<SegmentFrame> EvaluateModelFrame(const ModelFrame& frame, const Cgm1Subject& subject,
                                               const PointSet& points,
                                               const SegmentFrames& segments);

// The rotation about z that kLike frames apply, [[c, s, 0], [-s, c, 0], [0, 0, 1]] (pyCGM2's
// convention for the tibial torsion).
Eigen::Matrix3d TorsionRotation(double angle_rad);

}  // namespace hamilton
