#include "solve/calibrate_subject.h"

#include <cctype>
#include <sstream>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "core/io/subject_io.h"
#include "core/io/text_io.h"
#include "solve/cgm1_skeleton_toml.h"
#include "solve/model_alternatives.h"
#include "solve/model_reader.h"
#include "solve/rest_pose_calibration.h"

namespace hamilton {

namespace {

bool IsC3d(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".c3d";
}

}  // namespace

std::string CalibrateSubjectOptions::Check() const {
  if (model.empty()) return "model must be a model's name or file";
  return cgm1.Check();
}

std::string CalibrateSubjectSummary::Format() const {
  std::ostringstream out;
  out << "model: " << model << "\n" << calibration.Format();
  return out.str();
}

SubjectMeasurements GatherMeasurements(const std::filesystem::path& static_trial,
                                       const std::optional<std::filesystem::path>& subject_file) {
  SubjectMeasurements m;
  if (subject_file) m = ReadSubjectFile(*subject_file);
  if (IsC3d(static_trial))
    m.MergeFallback(SubjectFromC3dProcessing(ReadC3d(static_trial), static_trial.string()));
  return m;
}

CalibrateSubjectSummary CalibrateSubject(const std::filesystem::path& static_trial,
                                         const std::optional<std::filesystem::path>& subject_file,
                                         const std::filesystem::path& out,
                                         const CalibrateSubjectOptions& options) {
  const std::string problem = options.Check();
  if (!problem.empty()) throw InputError("", "--model", problem);
  const MarkerTrajectories trial = ReadMarkersOnly(static_trial);
  const Model model = ModelForTrial(LoadModel(options.model), MarkerIndex(trial));
  if (IsRestPoseModel(model)) {
    RestPoseCalibration rest =
        CalibrateRestPoseModel(model, trial, static_trial.string(),
                               GatherMeasurements(static_trial, subject_file), options.cgm1);
    WriteSkeletonToml(out, rest.skeleton);
    return CalibrateSubjectSummary{options.model, rest.summary, out};
  }
  const Cgm1Calibration calibration =
      CalibrateCgm1(model, trial, static_trial.string(),
                    GatherMeasurements(static_trial, subject_file), options.cgm1);
  Cgm1SkeletonFile file;
  // A model file is remembered by its absolute path, so that solving from elsewhere finds it.
  const bool is_path = options.model.find('/') != std::string::npos ||
                       std::filesystem::path(options.model).extension() == ".toml";
  file.model = is_path ? std::filesystem::absolute(options.model).string() : options.model;
  file.static_trial = static_trial.filename().string();
  file.subject = calibration.subject;
  file.rigid = calibration.rigid;
  WriteCgm1SkeletonToml(out, file);
  return CalibrateSubjectSummary{options.model, calibration.summary, out};
}

}  // namespace hamilton
