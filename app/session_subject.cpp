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

// The static take's centroids and the rig, both in session.toml's camera order.
MarkerTrajectories ReconstructStatic(const SessionPaths& paths, const SessionConfig& session,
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
    const fs::path csv = paths.static_csv(session.subject->static_take, name);
    CheckInput(fs::is_regular_file(csv), csv.string(), "",
               "the static take named by session.toml [subject].static has no centroids for "
               "camera '" +
                   name + "'");
    centroids.push_back(ReadCentroidCsv(csv, 0));
    frames = std::max(frames, centroids.back().frames.size());
  }
  for (CameraCentroids& camera : centroids) camera.frames.resize(frames);
  return Reconstruct(rig, centroids, session.rate_hz, &labels, options, summary);
}

// subject.toml's Height (mm) in metres, else the template's own height.
double TemplateHeight(const SessionPaths& paths, const Model& model, std::string* source) {
  if (fs::is_regular_file(paths.subject_toml()))
    if (const std::optional<double> h = ReadSubjectToml(paths.subject_toml()).Get("Height")) {
      *source = paths.subject_toml().string() + " [subject].Height";
      CheckInput(*h > 500.0 && *h < 2500.0, paths.subject_toml().string(), "[subject].Height",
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
  const std::string problem = reconstruct.Check();
  return problem.empty() ? calibration.Check() : problem;
}

SessionSubjectSummary CalibrateSessionSubject(const fs::path& dir,
                                              const SessionSubjectOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "SessionSubjectOptions: " + problem);
  const SessionPaths paths(dir);
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  CheckInput(session.subject.has_value(), paths.session_toml().string(), "[subject]",
             "no [subject] table: nothing says which model and static take calibrate the subject");
  SessionSubjectSummary summary;
  summary.model = session.subject->model;
  const fs::path named = dir / session.subject->static_take;
  const Model model = LoadModel(session.subject->model);
  summary.model_markers = static_cast<int>(model.markers.size());
  if (fs::is_regular_file(named)) {
    summary.static_trial = named;
  } else {
    CheckInput(fs::is_directory(named), paths.session_toml().string(), "[subject].static",
               "no static take '" + session.subject->static_take + "' in " + dir.string());
    summary.reconstructed = true;
    summary.height_m = TemplateHeight(paths, model, &summary.height_source);
    const Skeleton labels = TemplateSkeleton(model, summary.height_m);
    ReconstructSummary reconstruction;
    MarkerTrajectories trial =
        ReconstructStatic(paths, session, labels, options.reconstruct, &reconstruction);
    summary.static_frames = trial.num_frames;
    summary.labelling = reconstruction.labelling;
    for (int m = 0; m < trial.num_markers(); ++m)
      for (int f = 0; f < trial.num_frames; ++f)
        if (trial.Valid(f, m)) {
          ++summary.labelled_markers;
          break;
        }
    trial.first_frame = 0;
    summary.static_trial = paths.results() / "static.trc";
    WriteTrc(summary.static_trial, trial);
  }
  CalibrateSubjectOptions calibrate;
  calibrate.model = session.subject->model;
  calibrate.cgm1 = options.calibration;
  for (const std::string& f : session.subject->functional) {
    // A take of centroids would need labelling in motion, which the template (a T-pose) cannot.
    CheckInput(fs::is_regular_file(dir / f), paths.session_toml().string(), "[subject].functional",
               "no functional trial '" + f + "' in " + dir.string() +
                   " (a labelled C3D or TRC file; takes of centroids are not supported yet)");
    calibrate.functional.push_back(dir / f);
  }
  const std::optional<fs::path> subject_file = fs::is_regular_file(paths.subject_toml())
                                                   ? std::optional(paths.subject_toml())
                                                   : std::nullopt;
  summary.skeleton_path = paths.skeleton_toml();
  summary.calibration =
      CalibrateSubject(summary.static_trial, subject_file, summary.skeleton_path, calibrate);
  return summary;
}

}  // namespace hamilton
