#pragma once
// The subject step of `hamilton run` (and `hamilton calibrate-subject DIR`): a session without a
// skeleton.toml whose session.toml has a [subject] table gets its subject calibrated from the
// static take before the capture is reconstructed (reconstruction labels the capture against the
// calibrated skeleton):
//   1. the static take: static/<camera>.csv centroids (the capture's format) reconstructed with
//      the session's rig.toml and labelled against the model's nominal marker template scaled by
//      the subject's Height (solve/model_template.h), written to results/static.trc; or a
//      labelled C3D/TRC file named by [subject].static (relative to the session);
//   2. subject calibration (solve/calibrate_subject.h) with the model and DIR/subject.toml, and
//      the functional trials of [subject].functional (SCoRE): labelled files, or take folders of
//      centroids reconstructed and labelled against the skeleton calibrated from the static
//      trial alone (results/static_skeleton.toml), written to results/<take>.trc;
//   3. DIR/skeleton.toml, written atomically, only when all succeeded.
// It spans two stages (reconstruct, solve), so it lives with the program, as a library that tests
// call too.

#include <filesystem>
#include <string>
#include <vector>

#include "reconstruct/reconstruct_session.h"
#include "solve/calibrate_subject.h"

namespace hamilton {

struct SessionSubjectOptions {
  ReconstructOptions reconstruct;  // of the static take; its labelling fits the template
  // Of a functional take of centroids ([subject].functional names a take folder): labelled, as
  // the capture is, against the skeleton calibrated from the static take alone.
  ReconstructOptions functional;
  Cgm1CalibrationOptions calibration;

  SessionSubjectOptions();
  std::string Check() const;
};

// A functional take of centroids, reconstructed.
struct SessionFunctionalTake {
  std::string take;             // as session.toml names it
  std::filesystem::path trial;  // the labelled trial written (beside the static trial)
  int frames = 0;
  int labelled_markers = 0;  // skeleton markers that got a trajectory
  double coverage = 0.0;     // share of the output samples that hold a position
};

struct SessionSubjectSummary {
  std::string name;  // [[subject]] name (empty for a single [subject])
  std::string model;
  std::filesystem::path static_trial;  // the labelled static trial calibrated on
  bool reconstructed = false;          // from centroids (else a labelled file was given)
  double height_m = 0.0;               // the template's scale: subject.toml's Height
  std::string height_source;
  int static_frames = 0;
  int labelled_markers = 0;  // template markers that got a trajectory
  int model_markers = 0;
  LabellingSummary labelling;
  std::vector<SessionFunctionalTake> functional_takes;
  CalibrateSubjectSummary calibration;
  std::filesystem::path skeleton_path;
};

// Throws InputError naming the file and key for a session without [subject], a missing static
// take, a model without a template for an unlabelled take, or (from calibration) a static trial
// that lacks markers the model needs.
SessionSubjectSummary CalibrateSessionSubject(const std::filesystem::path& dir,
                                              const SessionSubjectOptions& options = {});

// Several subjects (session.toml [[subject]], docs/two_subjects.md): the same steps for every
// subject (with only_missing, for those whose skeleton file does not exist yet), each with its own
// static take and measurements, writing results/<name>/static.trc and its skeleton file. Throws
// InputError as above, and for a session without [[subject]] tables.
std::vector<SessionSubjectSummary> CalibrateSessionSubjects(
    const std::filesystem::path& dir, const SessionSubjectOptions& options = {},
    bool only_missing = false);

}  // namespace hamilton
