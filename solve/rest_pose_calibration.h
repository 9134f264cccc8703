#pragma once
// Subject calibration of a rest-pose model: a model whose segment frames are all the world's axes
// at the static pose (`frame = { method = "world", origin = ... }`, docs/models.md), such as the
// synthetic humanoid's (solve/models/humanoid.toml). The static pose is the skeleton's rest pose
// (core/skeleton.h: every segment frame parallel to the world at rest), so the calibrated
// skeleton is the static pose itself: every segment jointed at its frame's origin as the model
// finds it from the static trial's mean marker positions and the subject's measurements, and each
// marker at its mean position minus its segment's origin. One skeleton segment per model segment,
// with or without markers, in the model file's order.

#include <string>

#include "core/skeleton.h"
#include "core/subject.h"
#include "core/trajectories.h"
#include "solve/cgm1_calibration.h"
#include "solve/model.h"

namespace hamilton {

// True when every segment of `model` has a `world` frame.
bool IsRestPoseModel(const Model& model);

struct RestPoseCalibration {
  Skeleton skeleton;
  // Measurements used (with their sources), segment lengths computed (mm: each segment's joint to
  // its parent's), per-marker static residuals (solve/cgm1_static_offsets.h).
  Cgm1CalibrationSummary summary;
};

// Throws InputError(static_file, ...) naming the model markers the trial lacks, a segment whose
// origin the static trial does not give, or a segment listed before its parent; and as
// ResolveCgm1Measurements for the measurements.
RestPoseCalibration CalibrateRestPoseModel(const Model& model,
                                           const MarkerTrajectories& static_trial,
                                           const std::string& static_file,
                                           const SubjectMeasurements& measurements,
                                           const Cgm1CalibrationOptions& options = {});

}  // namespace hamilton
