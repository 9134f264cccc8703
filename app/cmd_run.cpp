// hamilton run DIR: calibrate (when the session has a calibration take), calibrate the subject
// (when it has no skeleton.toml but a [subject] table: app/session_subject.h), reconstruct, solve
// (when it has a skeleton.toml), each with its default options, and record the time of each stage
// in DIR/results/timing.toml for `hamilton evaluate`; then the HTML report (app/cmd_report.cpp).
// Gap filling follows session.toml's [fill] (app/session_fill.h): reconstruct fills what its steps
// can, and a `model` step fills after solve. With a skeleton, the stretches the labeller left
// unlabelled or unsure are labelled from the solved pose after solve (app/session_relabel.h) and
// the take solved again when one took a label.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/calibration_figures.h"
#include "app/commands.h"
#include "app/fill_summary.h"
#include "app/session_fill.h"
#include "app/session_relabel.h"
#include "app/session_subject.h"
#include "app/window_flags.h"
#include "calib/calibrate_rig.h"
#include "calib/session_corners.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "reconstruct/reconstruct_session.h"
#include "reconstruct/windowed_session.h"
#include "solve/solve_session.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton::app {

namespace fs = std::filesystem;

namespace {

struct RunArgs {
  fs::path dir;
  bool keep_rig = false;            // use an existing rig.toml instead of calibrating
  bool no_report = false;           // skip results/report/index.html
  bool no_model_labelling = false;  // skip the labelling from the solved pose
  bool no_group_labelling = false;  // of it, skip the group assignment of returning segments
  bool bump_intrinsics = false;     // a bumped camera's intrinsics re-solved too
  WindowOptions window;             // long takes window by window (docs/streaming.md)
};

double Calibrate(const fs::path& dir) {
  RigCalibrationOptions options;
  if (ShowProgress())
    options.progress = [](const std::string& stage, int done, int total) {
      ProgressLine("calibrate: %s %d%s", stage.c_str(), done,
                   total > 0 ? ("/" + std::to_string(total)).c_str() : "");
    };
  RigCalibrationSummary summary;
  const Rig rig = CalibrateSession(dir, options, &summary);
  ClearProgressLine();
  WriteRigToml(SessionPaths(dir).rig_toml(), rig);
  WriteBoardCalibrationFigures(dir, rig, summary);
  std::printf("calibrate    %zu cameras, RMS reprojection error %.4f px, %.2f s -> rig.toml\n",
              rig.cameras.size(), summary.rms_px, summary.time_s);
  return summary.time_s;
}

// Returns the seconds taken; `frames` gets the take's length (session.toml may leave it out),
// `windows` the number of windows it went through (1: the whole take at once).
double Reconstruct(const RunArgs& args, const GapFillOptions& fill, int* frames, int* windows) {
  ReconstructProgress progress;
  if (ShowProgress())
    progress = [](const std::string& stage, double fraction) {
      ProgressLine("reconstruct: %s %3.0f %%", stage.c_str(), 100.0 * fraction);
    };
  const auto start = std::chrono::steady_clock::now();
  ReconstructOptions options;
  options.gap_fill = fill;
  options.bump_check.resolve_intrinsics = args.bump_intrinsics;
  const WindowedSessionSummary windowed =
      ReconstructSessionWindowed(args.dir, options, args.window, progress);
  const ReconstructSummary& summary = windowed.reconstruct;
  *windows = windowed.windows;
  ClearProgressLine();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "reconstruct  %d frames, %d markers (%s), %.1f %% of samples present, %.2f s (%.0f "
      "frames/s) -> results/markers.{c3d,trc}\n",
      summary.frames, summary.markers, summary.labelled ? "labelled" : "unlabelled",
      100.0 * summary.coverage, seconds, summary.frames / seconds);
  if (windowed.windows > 1)
    std::printf("             %d windows of %g s (%g s read on each side)\n", windowed.windows,
                args.window.window_s, args.window.overlap_s);
  else if (!windowed.whole_take_reason.empty())
    std::printf(
        "             note: a take longer than --window %g s, reconstructed whole in "
        "memory (%s)\n",
        args.window.window_s, windowed.whole_take_reason.c_str());
  PrintFillsByMethod(summary.gap_fill);
  if (!summary.subject_labelling.subjects.empty())
    std::printf(
        "             %zu subjects labelled their own markers; %d tracks claimed by more than "
        "one (%d left unlabelled)\n",
        summary.subject_labelling.subjects.size(), summary.subject_labelling.contested_tracks,
        summary.subject_labelling.unresolved_tracks);
  for (const CameraChange& c : summary.bump_check.changes)
    std::printf(
        "             %s moved from frame %d (turned %.4f deg): repaired -> "
        "results/rig_changes.toml\n",
        c.name.c_str(), c.from_frame, c.turn_deg);
  for (const CameraChange& c : summary.bump_check.unrepaired)
    std::printf("             warning: %s seems to move at frame %d, no pose explains it\n",
                c.name.c_str(), c.from_frame);
  *frames = summary.frames;
  return seconds;
}

double Solve(const fs::path& dir) {
  SolveProgress progress;
  if (ShowProgress())
    progress = [](int done, int total) { ProgressLine("solve: frame %d/%d", done, total); };
  const auto start = std::chrono::steady_clock::now();
  const SolveSessionSummary summary = SolveSession(dir, {}, progress);
  ClearProgressLine();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "solve        %d frames, marker residual %.3f mm RMS, %.2f s (%.0f frames/s) -> "
      "results/{joints.csv,motion.bvh}\n",
      summary.solve.frames, summary.solve.marker_rmse_mm, seconds, summary.solve.frames / seconds);
  return seconds;
}

void PrintSubject(const fs::path& dir, const SessionSubjectSummary& s, double seconds) {
  if (s.reconstructed)
    std::printf(
        "static       %d frames, %d of %d model markers labelled against the %s template "
        "(height %.3f m from %s; %d matched, %.1f mm RMS) -> %s\n",
        s.static_frames, s.labelled_markers, s.model_markers, s.model.c_str(), s.height_m,
        s.height_source.c_str(), s.labelling.tpose_matched, 1000.0 * s.labelling.tpose_rms_m,
        fs::relative(s.static_trial, dir).string().c_str());
  for (const SessionFunctionalTake& f : s.functional_takes)
    std::printf(
        "functional   %d frames, %d markers labelled against the static take's skeleton, %.1f %% "
        "of samples present -> %s\n",
        f.frames, f.labelled_markers, 100.0 * f.coverage,
        fs::relative(f.trial, dir).string().c_str());
  double worst_mm = 0.0;
  for (const MarkerResidual& r : s.calibration.calibration.residuals)
    worst_mm = std::max(worst_mm, r.rms_mm);
  std::printf(
      "subject      %s%smodel %s, %d static frames, worst marker residual %.2f mm RMS, %.2f s -> "
      "%s\n",
      s.name.c_str(), s.name.empty() ? "" : ": ", s.model.c_str(),
      s.calibration.calibration.frames_used, worst_mm, seconds,
      fs::relative(s.skeleton_path, dir).string().c_str());
}

void CalibrateSubjectStep(const fs::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  const SessionSubjectSummary s = CalibrateSessionSubject(dir);
  PrintSubject(dir, s,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

// Several subjects (docs/two_subjects.md): each one without a skeleton file calibrated from its
// static take.
void CalibrateSubjectsStep(const fs::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  const std::vector<SessionSubjectSummary> subjects = CalibrateSessionSubjects(dir, {}, true);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const SessionSubjectSummary& s : subjects)
    PrintSubject(dir, s, seconds / static_cast<double>(subjects.size()));
}

// Each subject with a skeleton file solved into results/<name>/; the seconds of the solves
// (nullopt: none ran).
std::optional<double> SolveSubjects(const fs::path& dir, const SessionConfig& session) {
  const SessionPaths paths(dir);
  std::optional<double> total;
  for (const SessionSubject& subject : session.subjects) {
    if (!fs::exists(paths.subject_skeleton(subject))) {
      std::printf("solve        %s skipped: no %s\n", subject.name.c_str(),
                  subject.skeleton.c_str());
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    const SolveSessionSummary summary = SolveSessionSubject(
        dir, paths.subject_skeleton(subject), subject.prefix, paths.subject_results(subject));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    total = total.value_or(0.0) + seconds;
    std::printf(
        "solve        %s: %d frames, marker residual %.3f mm RMS, %.2f s -> "
        "results/%s/{joints.csv,motion.bvh}\n",
        subject.name.c_str(), summary.solve.frames, summary.solve.marker_rmse_mm, seconds,
        subject.name.c_str());
  }
  return total;
}

// The labelling from the solved pose (app/session_relabel.h); the seconds it took, and in
// *changed whether a stretch took a label.
double ModelLabellingStep(const fs::path& dir, const GapFillOptions& fill, bool group_segments,
                          bool* changed) {
  const auto start = std::chrono::steady_clock::now();
  SessionRelabelOptions options;
  options.group_segments = group_segments;
  const SessionRelabelSummary s = RelabelSessionFromModel(dir, fill, options);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ModelLabellingSummary& l = s.labelling;
  std::printf(
      "labels       from the solved pose (%d round%s, %d frames, %.3f mm RMS): %d stretches "
      "reconsidered, %d confirmed, %d relabelled, %d unlabelled tracks labelled (%ld samples), "
      "%d beyond the gate, %d unsure; %d of %d exchanges kept; %.2f s -> "
      "results/{markers.c3d,markers.trc,labels.csv}\n",
      s.rounds, s.rounds == 1 ? "" : "s", s.solved_frames, s.marker_rmse_mm, l.candidates, l.kept,
      l.relabelled, l.labelled, l.samples, l.outside_gate, l.ambiguous, s.swaps_repaired,
      s.swap_hypotheses, seconds);
  const SegmentReturnSummary& g = s.segments;
  std::printf(
      "labels       returning segments as a group: %d stretches, %d assigned, %d tracks labelled "
      "(%ld samples), %d beyond the bound, %d unsure\n",
      g.stretches, g.assigned, g.tracks_labelled, g.samples, g.outside_bound, g.ambiguous);
  *changed = s.Changed();
  return seconds;
}

// The model step of [fill] after solve (app/session_fill.h); prints every fill of the take.
void ModelFillStep(const fs::path& dir, const SessionConfig& session, const GapFillOptions& fill) {
  if (!session.subjects.empty() || !fs::exists(SessionPaths(dir).skeleton_toml())) {
    std::printf("fill         model step skipped: %s\n",
                session.subjects.empty() ? "no skeleton.toml" : "not done for several subjects");
    return;
  }
  const auto start = std::chrono::steady_clock::now();
  const SessionModelFillSummary s = FillSessionGapsWithModel(dir, fill);
  std::printf(
      "fill         %d gaps (%d samples) filled again with the model step (IK of the measured "
      "samples: %d "
      "frames solved, %.3f mm RMS), %.2f s -> results/{markers.c3d,markers.trc,fills.csv}\n",
      s.gap_fill.gaps_filled, s.gap_fill.samples_filled, s.model.solve.solved_frames,
      s.model.solve.marker_rmse_mm,
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  PrintFillsByMethod(s.gap_fill);
}

// The report is the run's last step; the stages' results are written by then, so a report that
// cannot be written (no JavaScript bundle in this build, say) is told on stderr and not fatal.
void WriteReportStep(const fs::path& dir) {
  const auto start = std::chrono::steady_clock::now();
  try {
    const fs::path page = WriteSessionReport(dir);
    std::printf("report       %.2f s -> %s\n",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                fs::relative(page, dir).string().c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "report       not written: %s\n", e.what());
  }
}

void Run(const RunArgs& args) {
  const SessionPaths paths(args.dir);
  CheckInput(fs::is_regular_file(paths.session_toml()), paths.session_toml().string(), "",
             "not a session folder (no session.toml)");
  const SessionConfig session = ReadSessionToml(paths.session_toml());
  TimingEvaluation timing;
  timing.frames = session.frames;
  timing.rate_hz = session.rate_hz;

  const bool have_take = fs::is_directory(paths.wand_dir()) ||
                         (!session.cameras.empty() &&
                          (fs::exists(paths.calibration_corners(session.cameras.front())) ||
                           HasCalibrationImages(args.dir, session.cameras.front())));
  if (have_take && !(args.keep_rig && fs::exists(paths.rig_toml()))) {
    timing.calibrate_s = fs::is_directory(paths.wand_dir()) ? CalibrateWandTake(args.dir, {}, true)
                                                            : Calibrate(args.dir);
  } else {
    CheckInput(
        fs::exists(paths.rig_toml()), paths.rig_toml().string(), "",
        "no calibration take (calibration/<camera>.corners.csv, calibration/<camera>/ images or "
        "calibration/<camera>.mp4) and no rig.toml");
    std::printf("calibrate    skipped: using the existing rig.toml\n");
  }
  if (!session.subjects.empty()) {
    CalibrateSubjectsStep(args.dir);
  } else if (!fs::exists(paths.skeleton_toml()) && session.subject) {
    CalibrateSubjectStep(args.dir);
  }
  const GapFillOptions fill = SessionGapFillOptions(session, paths.session_toml());
  int windows = 1;
  timing.reconstruct_s = Reconstruct(args, fill, &timing.frames, &windows);
  if (!session.subjects.empty()) {
    timing.solve_s = SolveSubjects(args.dir, session);
  } else if (fs::exists(paths.skeleton_toml())) {
    timing.solve_s = Solve(args.dir);
  } else {
    std::printf("solve        skipped: no skeleton.toml\n");
  }
  bool relabelled = false;
  if (timing.solve_s && !args.no_model_labelling && windows > 1)
    std::printf(
        "relabel      skipped: a windowed take (the labelling from the solved pose needs "
        "the whole take; docs/model_labelling.md)\n");
  else if (timing.solve_s && !args.no_model_labelling && fs::exists(paths.markers_c3d()))
    *timing.reconstruct_s +=
        ModelLabellingStep(args.dir, fill, !args.no_group_labelling, &relabelled);
  if (relabelled)
    *timing.solve_s +=
        session.subjects.empty() ? Solve(args.dir) : SolveSubjects(args.dir, session).value_or(0.0);
  if (HasModelStep(fill)) ModelFillStep(args.dir, session, fill);
  WriteTiming(paths.results() / "timing.toml", timing);
  const double processing = timing.reconstruct_s.value_or(0) + timing.solve_s.value_or(0);
  std::printf("take %.2f s (%d frames at %.0f Hz); reconstruct + solve %.2f s: %.2f x real time\n",
              timing.frames / session.rate_hz, timing.frames, session.rate_hz, processing,
              processing > 0 ? timing.frames / session.rate_hz / processing : 0.0);
  if (!args.no_report) WriteReportStep(args.dir);
}

}  // namespace

void RegisterRun(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "Run the whole pipeline on a session folder: calibrate (from the calibration take, when\n"
      "there is one), calibrate the subject from the static take (when there is no skeleton.toml\n"
      "and session.toml has a [subject] table), reconstruct, solve (when there is a\n"
      "skeleton.toml). Stage times go to\n"
      "results/timing.toml; the HTML report to results/report/index.html.");
  cmd->add_option("DIR", args->dir, "session folder")->required();
  cmd->add_flag("--keep-rig", args->keep_rig,
                "use the session's rig.toml when there is one instead of calibrating again");
  cmd->add_flag("--no-report", args->no_report, "do not write results/report/index.html");
  cmd->add_flag("--no-model-labelling", args->no_model_labelling,
                "do not label the unlabelled and unsure stretches from the solved pose after\n"
                "solve (docs/model_labelling.md)");
  cmd->add_flag("--no-group-labelling", args->no_group_labelling,
                "of the labelling from the solved pose, leave out the group assignment of the\n"
                "tracks of a segment that comes back with none of its markers labelled");
  cmd->add_flag("--bump-intrinsics", args->bump_intrinsics,
                "re-solve a moved camera's intrinsics too, as hamilton reconstruct\n"
                "--bump-intrinsics (docs/bumped_cameras.md)");
  AddWindowFlags(cmd, &args->window);
  cmd->callback([args] { Run(*args); });
}

}  // namespace hamilton::app
