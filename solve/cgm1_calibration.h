#pragma once
// Subject calibration of the Conventional Gait Model 1.0 from a static trial, as Plug-in Gait does
// it: marker positions averaged over the static frames, the subject's measurements (with the
// model's regressions for what is missing), the Davis hip centres, and the static offsets of the
// feet (plantar flexion and rotation between the toe -> ankle-centre axis and the toe -> heel axis,
// the heel lowered to the toe's height for a flat foot). Static offsets given as inputs
// (LeftStaticPlantFlex, ...) are ignored and listed.

#include <map>
#include <string>
#include <vector>

#include "core/subject.h"
#include "core/trajectories.h"
#include "solve/cgm1_rigid_skeleton.h"
#include "solve/cgm1_subject.h"
#include "solve/model.h"

namespace hamilton {

struct Cgm1CalibrationOptions {
  // Static frames used (0-based, inclusive); last_frame < 0 means the last frame of the trial.
  int first_frame = 0;
  int last_frame = -1;
  // The model's marker diameter when the subject gives none, millimetres (Vicon's default).
  double default_marker_diameter_mm = 14.0;
  // Joint centres already found by SCoRE (solve/functional_centres.h), by point name, in the
  // parent segment's frame, metres; they replace those points' fallbacks. Empty: none.
  std::map<std::string, Eigen::Vector3d> functional_centres;

  std::string Check() const;
};

// One measurement as calibration used it.
struct UsedMeasurement {
  std::string name;  // Vicon's subject-parameter name
  double value = 0.0;
  std::string unit;    // "mm", "rad", "kg", ""
  std::string source;  // where it came from, or "estimated: <how>"
};

// How well the static trial fits the calibrated model: each marker's RMS distance over the static
// frames from its mean position in its segment's frame (how rigidly it moved with the segment).
struct MarkerResidual {
  std::string marker;
  std::string segment;
  double rms_mm = 0.0;
  double max_mm = 0.0;
  int frames = 0;
};

struct Cgm1CalibrationSummary {
  int frames_used = 0;
  std::vector<UsedMeasurement> used;        // every value the model used, with its source
  std::vector<UsedMeasurement> computed;    // what calibration computed (static offsets, ...)
  std::vector<std::string> ignored_inputs;  // inputs that calibration computes itself
  std::vector<MarkerResidual> residuals;

  std::string Format() const;  // a few lines and tables for people
};

struct Cgm1Calibration {
  Cgm1Subject subject;
  Cgm1RigidSkeleton rigid;  // the static pose as a rigid skeleton, for IK mode
  Cgm1CalibrationSummary summary;
};

// `model` is cgm1 or cgm1-lower (or a model file with their constructions). Throws
// InputError(static_file, ...) naming the model markers the trial lacks, or a measurement's source
// and key when it is out of range or missing with no regression for it.
Cgm1Calibration CalibrateCgm1(const Model& model, const MarkerTrajectories& static_trial,
                              const std::string& static_file,
                              const SubjectMeasurements& measurements,
                              const Cgm1CalibrationOptions& options = {});

}  // namespace hamilton
