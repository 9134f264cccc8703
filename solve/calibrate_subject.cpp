#include "solve/calibrate_subject.h"

#include <cctype>
#include <sstream>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "core/io/subject_io.h"
#include "core/io/text_io.h"
#include "solve/cgm1_measurements.h"
#include "solve/cgm1_skeleton_toml.h"
#include "solve/model_alternatives.h"
#include "solve/model_reader.h"
#include "solve/rest_pose_calibration.h"
#include "solve/static_trial.h"

namespace hamilton {

namespace {

bool IsC3d(const std::filesystem::path& path) {
  std::string e = path.extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ".c3d";
}

// The SCoRE centres of the model's score points over the functional trials, in the static
// pose's parent frames (built from the static means and the resolved measurements).
std::vector<FunctionalCentreSummary> FunctionalCentres(const Model& model,
                                                       const MarkerTrajectories& trial,
                                                       const std::string& file,
                                                       const SubjectMeasurements& measurements,
                                                       CalibrateSubjectOptions* options) {
  if (options->functional.empty())  // only the fallbacks to list
    return FindFunctionalCentres(model, Cgm1Subject{}, PointSet{}, {}, options->score,
                                 &options->cgm1.functional_centres);
  std::vector<FunctionalTrial> trials;
  for (const std::filesystem::path& path : options->functional)
    trials.push_back(FunctionalTrial{path.string(), ReadMarkersOnly(path)});
  const MarkerIndex index(trial);
  CheckStaticMarkers(index, model.markers, file);
  const int last = StaticLastFrame(trial, options->cgm1, file);
  const PointSet means = StaticMeanPoints(trial, index, options->cgm1.first_frame, last);
  Cgm1Subject subject;
  Cgm1CalibrationSummary unused;
  ResolveCgm1Measurements(measurements, MeasureStaticGeometry(means), options->cgm1, &subject,
                          &unused);
  return FindFunctionalCentres(model, subject, means, trials, options->score,
                               &options->cgm1.functional_centres);
}

}  // namespace

std::string CalibrateSubjectOptions::Check() const {
  if (model.empty()) return "model must be a model's name or file";
  if (std::string p = score.Check(); !p.empty()) return p;
  return cgm1.Check();
}

std::string CalibrateSubjectSummary::Format() const {
  std::ostringstream out;
  out << "model: " << model << "\n" << calibration.Format();
  if (!functional.empty()) out << "joint centres:\n" << FormatFunctionalCentres(functional);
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
                                         const CalibrateSubjectOptions& given) {
  const std::string problem = given.Check();
  if (!problem.empty()) throw InputError("", "--model", problem);
  CalibrateSubjectOptions options = given;
  const MarkerTrajectories trial = ReadMarkersOnly(static_trial);
  const Model model = ModelForTrial(LoadModel(options.model), MarkerIndex(trial));
  const SubjectMeasurements measurements = GatherMeasurements(static_trial, subject_file);
  const std::vector<FunctionalCentreSummary> functional =
      FunctionalCentres(model, trial, static_trial.string(), measurements, &options);
  if (IsRestPoseModel(model)) {
    RestPoseCalibration rest =
        CalibrateRestPoseModel(model, trial, static_trial.string(), measurements, options.cgm1);
    WriteSkeletonToml(out, rest.skeleton);
    return CalibrateSubjectSummary{options.model, rest.summary, functional, out};
  }
  const Cgm1Calibration calibration =
      CalibrateCgm1(model, trial, static_trial.string(), measurements, options.cgm1);
  Cgm1SkeletonFile file;
  // A model file is remembered by its absolute path, so that solving from elsewhere finds it.
  const bool is_path = options.model.find('/') != std::string::npos ||
                       std::filesystem::path(options.model).extension() == ".toml";
  file.model = is_path ? std::filesystem::absolute(options.model).string() : options.model;
  file.static_trial = static_trial.filename().string();
  file.subject = calibration.subject;
  file.rigid = calibration.rigid;
  WriteCgm1SkeletonToml(out, file);
  return CalibrateSubjectSummary{options.model, calibration.summary, functional, out};
}

}  // namespace hamilton
