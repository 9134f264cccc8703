// `hamilton calibrate-subject STATIC --model NAME [--subject FILE] [--functional TRIAL...] --out
// skeleton.toml`: subject
// calibration from a static trial (solve/calibrate_subject.h); `hamilton calibrate-subject DIR`:
// the subject step of `hamilton run` alone, on a session (app/session_subject.h).
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/session_subject.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "solve/calibrate_subject.h"

namespace hamilton::app {

namespace {

struct CalibrateSubjectFlags {
  std::string static_trial;
  std::string model = "cgm1";
  std::string subject;
  std::string out;
  std::vector<std::string> functional;
};

void PrintSessionSubject(const SessionSubjectSummary& s) {
  if (!s.name.empty()) std::printf("subject %s\n", s.name.c_str());
  if (s.reconstructed)
    std::printf(
        "static take: %d frames, %d of %d model markers labelled against the %s template "
        "(height %.3f m from %s) -> %s\n",
        s.static_frames, s.labelled_markers, s.model_markers, s.model.c_str(), s.height_m,
        s.height_source.c_str(), s.static_trial.string().c_str());
  for (const SessionFunctionalTake& f : s.functional_takes)
    std::printf("functional take %s: %d frames, %d markers labelled, %.1f %% of samples -> %s\n",
                f.take.c_str(), f.frames, f.labelled_markers, 100.0 * f.coverage,
                f.trial.string().c_str());
  std::printf("%s", s.calibration.Format().c_str());
  std::printf("wrote %s\n", s.skeleton_path.string().c_str());
}

// One [subject], or every [[subject]] of the session (docs/two_subjects.md).
void RunOnSession(const std::filesystem::path& dir) {
  CheckInput(std::filesystem::is_regular_file(dir / "session.toml"), dir.string(), "",
             "not a session folder (no session.toml)");
  if (ReadSessionToml(dir / "session.toml").subjects.empty())
    return PrintSessionSubject(CalibrateSessionSubject(dir));
  for (const SessionSubjectSummary& s : CalibrateSessionSubjects(dir)) PrintSessionSubject(s);
}

void RunCalibrateSubject(const CalibrateSubjectFlags& flags) {
  if (std::filesystem::is_directory(flags.static_trial)) {
    CheckInput(flags.out.empty() && flags.subject.empty() && flags.functional.empty(),
               flags.static_trial, "--out, --subject, --functional",
               "a session folder takes its model, static (and functional) takes and subject.toml "
               "from session.toml [subject] and writes DIR/skeleton.toml");
    return RunOnSession(flags.static_trial);
  }
  CheckInput(!flags.out.empty(), "", "--out", "required with a static trial file");
  CheckInput(std::filesystem::is_regular_file(flags.static_trial), flags.static_trial, "",
             "no such file");
  std::optional<std::filesystem::path> subject;
  if (!flags.subject.empty()) {
    CheckInput(std::filesystem::is_regular_file(flags.subject), flags.subject, "", "no such file");
    subject = flags.subject;
  }
  CalibrateSubjectOptions options;
  options.model = flags.model;
  for (const std::string& f : flags.functional) {
    CheckInput(std::filesystem::is_regular_file(f), f, "--functional", "no such file");
    options.functional.emplace_back(f);
  }
  CheckOptions(options);
  const CalibrateSubjectSummary summary =
      CalibrateSubject(flags.static_trial, subject, flags.out, options);
  std::printf("%s", summary.Format().c_str());
  std::printf("wrote %s\n", summary.skeleton_path.string().c_str());
}

}  // namespace

void RegisterCalibrateSubject(CLI::App& app) {
  auto flags = std::make_shared<CalibrateSubjectFlags>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate-subject",
      "Subject calibration from a static trial (C3D or TRC): joint centres and the model's static\n"
      "offsets, measurements from --subject (subject.toml or a Vicon .vsk), else the static C3D's\n"
      "PROCESSING group, else the model's regressions. Prints what it used and estimated, with\n"
      "units, and a per-marker residual table; writes the calibrated subject (docs/models.md).\n"
      "On a session folder DIR: the subject step of `hamilton run` alone (session.toml [subject]:\n"
      "the model and the static take, labelled against the model's template when it is\n"
      "centroids; DIR/subject.toml), writing DIR/skeleton.toml (docs/subject_calibration.md).");
  cmd->add_option("static", flags->static_trial, "static trial, .c3d or .trc, or a session folder")
      ->required();
  cmd->add_option("--model", flags->model, "model: cgm1 (Plug-in Gait, full body) or cgm1-lower")
      ->capture_default_str();
  cmd->add_option("--subject", flags->subject, "subject measurements: subject.toml or FILE.vsk");
  cmd->add_option("--functional", flags->functional,
                  "functional trials (.c3d, .trc): the model's score joint centres (hips) by SCoRE")
      ->expected(1, -1);
  cmd->add_option("--out", flags->out,
                  "the calibrated subject to write (skeleton.toml); required with a file");
  cmd->callback([flags] { RunCalibrateSubject(*flags); });
}

}  // namespace hamilton::app
