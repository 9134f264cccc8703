#pragma once
// `hamilton calibrate-subject STATIC.c3d|.trc --model NAME [--subject subject.toml|FILE.vsk]
// --out skeleton.toml`: a subject calibrated from a static trial. The measurements come from the
// subject file when given, else (and for what it lacks) from the static C3D's PROCESSING group,
// else from the model's regressions; what calibration computes is never taken from an input.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "solve/cgm1_calibration.h"
#include "solve/functional_centres.h"
#include "solve/score_joint_centre.h"

namespace hamilton {

struct CalibrateSubjectOptions {
  std::string model = "cgm1";  // a shipped model (cgm1, cgm1-lower) or a model file
  Cgm1CalibrationOptions cgm1;
  // Functional trials (C3D/TRC, labelled): the model's `score` points (hips) from SCoRE over them
  // all (solve/functional_centres.h). Empty: those points use their fallbacks.
  std::vector<std::filesystem::path> functional;
  ScoreOptions score;

  std::string Check() const;
};

struct CalibrateSubjectSummary {
  std::string model;
  Cgm1CalibrationSummary calibration;
  std::vector<FunctionalCentreSummary> functional;  // one per score point of the model
  std::filesystem::path skeleton_path;
  std::string Format() const;
};

// The measurements for a static trial: `subject_file` (subject.toml or .vsk) first, then the
// PROCESSING group of a static C3D.
SubjectMeasurements GatherMeasurements(const std::filesystem::path& static_trial,
                                       const std::optional<std::filesystem::path>& subject_file);

// A rest-pose model (solve/rest_pose_calibration.h: every frame `world`, as the synthetic
// humanoid's) writes a plain skeleton.toml (docs/formats.md): the static pose as the rest pose.
// Throws InputError for an unknown model, a static trial missing markers (naming them and the
// file), or a bad measurement (naming its key). Writes `out` only when calibration succeeded.
CalibrateSubjectSummary CalibrateSubject(const std::filesystem::path& static_trial,
                                         const std::optional<std::filesystem::path>& subject_file,
                                         const std::filesystem::path& out,
                                         const CalibrateSubjectOptions& options = {});

}  // namespace hamilton
