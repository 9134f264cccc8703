#include "app/session_subject.h"

#include "core/error.h"
#include "core/io/subject_io.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "core/session.h"
#include "solve/model_reader.h"
#include "solve/model_template.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

// A take of centroids (the static take, a functional take: `key` names it in session.toml) and
// the rig, both in session.toml's camera order.
MarkerTrajectories ReconstructTake(const SessionPaths& paths, const SessionConfig& session,
                                   const std::string& take, const std::string& key,
                                   const Skeleton& labels, const ReconstructOptions& options,
                                   ReconstructSummary* summary) {
  const Rig file_rig = ReadRigToml(paths.rig_toml());
  Rig rig;
  std::vector<CameraCentroids> centroids;
  size_t frames = 0;
  for (const std::string& name : session.cameras) {
    const std::optional<int> index = file_rig.Find(name);
    CheckInput(index.has_value(), paths.rig_toml().string(), "[" + name + "]",
               "camera '" + name + "' of session.toml is not in the rig");
    rig.cameras.push_back(file_rig.cameras[*index]);
    const fs::path csv = paths.static_csv(take, name);
    CheckInput(
        fs::is_regular_file(csv), csv.string(), "",
        "the take named by session.toml " + key + " has no centroids for camera '" + name + "'");
    centroids.push_back(ReadCentroidCsv(csv, 0));
    frames = std::max(frames, centroids.back().frames.size());
  }
  for (CameraCentroids& camera : centroids) camera.frames.resize(frames);
  return Reconstruct(rig, centroids, session.rate_hz, &labels, options, summary);
}

// subject.toml's Height (mm) in metres, else the template's own height.
double TemplateHeight(const fs::path& measurements, const Model& model, std::string* source) {
  if (fs::is_regular_file(measurements))
    if (const std::optional<double> h = ReadSubjectToml(measurements).Get("Height")) {
      *source = measurements.string() + " [subject].Height";
      CheckInput(*h > 500.0 && *h < 2500.0, measurements.string(), "[subject].Height",
                 "want a height in millimetres, in (500, 2500)");
      return *h / 1000.0;
    }
  *source = "the template's own (no Height in subject.toml)";
  return model.template_height_m;
}

}  // namespace

SessionSubjectOptions::SessionSubjectOptions() {
  // The template is a generic body: the subject's limbs may end several centimetres from it.
  reconstruct.labelling.tpose_gate_m = 0.10;
  reconstruct.labelling.tpose_search_frames = 30;
  // The static take is a T-pose by protocol, and any-pose labelling matches marker distances to
  // within millimetres (reconstruct/segment_matching.h), which a generic template does not give.
  reconstruct.labelling.start = LabellingOptions::Start::kTPose;
  // A subject standing still keeps a marker that only two cameras see (a medial knee marker behind
  // the other leg) in that state for the whole take: Motive's 3-ray start rule would lose it, and
  // calibration needs every marker of the model.
  reconstruct.track_rays.min_rays_to_start = 2;
}

std::string SessionSubjectOptions::Check() const {
  if (std::string problem = reconstruct.Check(); !problem.empty()) return problem;
  if (std::string problem = functional.Check(); !problem.empty()) return "functional: " + problem;
  return calibration.Check();
}

namespace {

// Where one subject's files are (relative to nothing: full paths).
struct SubjectFiles {
  std::string model;
  std::string static_take;              // as session.toml names it
  fs::path measurements;                // subject.toml (may not exist)
  fs::path skeleton;                    // written
  fs::path static_trc;                  // the reconstructed static trial, written
  std::vector<std::string> functional;  // SCoRE trials, relative to the session
};

int MarkersSeen(const MarkerTrajectories& trial) {
  int seen = 0;
  for (int m = 0; m < trial.num_markers(); ++m)
    for (int f = 0; f < trial.num_frames; ++f)
      if (trial.Valid(f, m)) {
        ++seen;
        break;
      }
  return seen;
}

// The functional trials of [subject].functional: labelled files as they are; take folders of
// centroids reconstructed and labelled against the skeleton calibrated from the static trial
// alone (the model's fallback centres; written beside the static trial as static_skeleton.toml),
// as a lab labels its motion trials with the subject calibrated on the static one, and written
// as <take>.trc beside the static trial.
std::vector<fs::path> FunctionalTrials(const fs::path& dir, const SessionConfig& session,
                                       const SubjectFiles& files,
                                       const std::optional<fs::path>& subject_file,
                                       const CalibrateSubjectOptions& calibrate,
                                       const SessionSubjectOptions& options,
                                       SessionSubjectSummary* summary) {
  const SessionPaths paths(dir);
  std::vector<fs::path> trials;
  std::optional<Skeleton> labels;
  for (const std::string& f : files.functional) {
    if (fs::is_regular_file(dir / f)) {
      trials.push_back(dir / f);
      continue;
    }
    CheckInput(fs::is_directory(dir / f), paths.session_toml().string(), "[subject].functional",
               "no functional trial '" + f + "' in " + dir.string() +
                   " (a take folder of <camera>.csv centroids, or a labelled C3D or TRC file)");
    const fs::path results = files.static_trc.parent_path();
    if (!labels) {
      const fs::path first = results / "static_skeleton.toml";
      CalibrateSubject(summary->static_trial, subject_file, first, calibrate);
      labels = ReadSkeletonToml(first);
    }
    ReconstructSummary reconstruction;
    MarkerTrajectories trial = ReconstructTake(paths, session, f, "[subject].functional", *labels,
                                               options.functional, &reconstruction);
    trial.first_frame = 0;
    SessionFunctionalTake take;
    take.take = f;
    take.frames = trial.num_frames;
    take.labelled_markers = MarkersSeen(trial);
    take.coverage = reconstruction.coverage;
    take.trial = results / (fs::path(f).filename().string() + ".trc");
    WriteTrc(take.trial, trial);
    trials.push_back(take.trial);
    summary->functional_takes.push_back(take);
  }
  return trials;
}

SessionSubjectSummary CalibrateSubjectFiles(const fs::path& dir, const SessionConfig& session,
                                            const SubjectFiles& files,
                                            const SessionSubjectOptions& options) {
  const SessionPaths paths(dir);
  SessionSubjectSummary summary;
  summary.model = files.model;
  const fs::path named = dir / files.static_take;
  const Model model = LoadModel(files.model);
  summary.model_markers = static_cast<int>(model.markers.size());
  if (fs::is_regular_file(named)) {
    summary.static_trial = named;
  } else {
    CheckInput(fs::is_directory(named), paths.session_toml().string(), "[subject].static",
               "no static take '" + files.static_take + "' in " + dir.string());
    summary.reconstructed = true;
    summary.height_m = TemplateHeight(files.measurements, model, &summary.height_source);
    const Skeleton labels = TemplateSkeleton(model, summary.height_m);
    ReconstructSummary reconstruction;
    MarkerTrajectories trial =
        ReconstructTake(paths, session, files.static_take, "[subject].static", labels,
                        options.reconstruct, &reconstruction);
    summary.static_frames = trial.num_frames;
    summary.labelling = reconstruction.labelling;
    summary.labelled_markers = MarkersSeen(trial);
    trial.first_frame = 0;
    summary.static_trial = files.static_trc;
    WriteTrc(summary.static_trial, trial);
  }
  CalibrateSubjectOptions calibrate;
  calibrate.model = files.model;
  calibrate.cgm1 = options.calibration;
  const std::optional<fs::path> subject_file =
      fs::is_regular_file(files.measurements) ? std::optional(files.measurements) : std::nullopt;
  calibrate.functional =
      FunctionalTrials(dir, session, files, subject_file, calibrate, options, &summary);
  summary.skeleton_path = files.skeleton;
  summary.calibration =
      CalibrateSubject(summary.static_trial, subject_file, summary.skeleton_path, calibrate);
  return summary;
}

}  // namespace

SessionSubjectSummary CalibrateSessionSubject(const fs::path& dir,
                                              const SessionSubjectOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "SessionSubjectOptions: " + problem);
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  CheckInput(session.subject.has_value(), paths.session_toml().string(), "[subject]",
             "no [subject] table: nothing says which model and static take calibrate the subject");
  return CalibrateSubjectFiles(
      dir, session,
      {session.subject->model, session.subject->static_take, paths.subject_toml(),
       paths.skeleton_toml(), paths.results() / "static.trc", session.subject->functional},
      options);
}

std::vector<SessionSubjectSummary> CalibrateSessionSubjects(const fs::path& dir,
                                                            const SessionSubjectOptions& options,
                                                            bool only_missing) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "SessionSubjectOptions: " + problem);
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  CheckInput(!session.subjects.empty(), paths.session_toml().string(), "[[subject]]",
             "no [[subject]] tables");
  std::vector<SessionSubjectSummary> summaries;
  for (const SessionSubject& s : session.subjects) {
    if (only_missing && fs::exists(paths.subject_skeleton(s))) continue;
    fs::create_directories(paths.subject_results(s));
    summaries.push_back(CalibrateSubjectFiles(
        dir, session,
        {s.model, s.static_take, paths.subject_measurements(s), paths.subject_skeleton(s),
         paths.subject_results(s) / "static.trc", s.functional},
        options));
    summaries.back().name = s.name;
  }
  return summaries;
}

}  // namespace hamilton
