// `hamilton solve DIR`: per-frame quaternion IK of a session's labelled markers (solve/), writing
// DIR/results/joints.csv and DIR/results/motion.bvh. `hamilton solve MOTION.c3d|.trc --skeleton
// skeleton.toml --out DIR [--method direct]`: a lab's labelled trial with a calibrated subject
// (solve/solve_lab_file.h), writing DIR/angles.csv and DIR/solved.c3d.
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "app/commands.h"
#include "core/error.h"
#include "core/io/text_io.h"
#include "core/session.h"
#include "solve/cgm1_ik.h"
#include "solve/solve_lab_file.h"
#include "solve/solve_session.h"

namespace hamilton::app {

namespace {

struct SolveFlags {
  std::string dir;
  std::string loss = "huber";
  double loss_scale_mm = 15.0;
  double prior_mm_per_rad = 30.0;
  double rest_prior_mm_per_rad = 3.0;
  int max_iterations = 50;
  int first_frame_iterations = 200;
  bool no_bvh = false;
  int chunk_frames = SolveSessionOptions().chunk_frames;
  std::string skeleton;  // lab-file mode
  std::string out;
  std::string method = "direct";
  std::set<std::string> given;  // the IK flags given on the command line ("--loss", ...)
};

IkLoss ParseLoss(const std::string& name) {
  static const std::map<std::string, IkLoss> kLosses = {
      {"none", IkLoss::kTrivial}, {"huber", IkLoss::kHuber}, {"cauchy", IkLoss::kCauchy}};
  const auto it = kLosses.find(name);
  if (it == kLosses.end())
    throw InputError("", "--loss", "unknown loss '" + name + "' (none, huber or cauchy)");
  return it->second;
}

// The IK options: `base` with every flag the user gave (a session solve starts from the flags'
// defaults, a calibrated subject's trial from Cgm1IkSolveOptions()).
SolveOptions SolveOptionsFromFlags(const SolveFlags& flags, SolveOptions solve) {
  const auto given = [&](const char* name) { return flags.given.count(name) > 0; };
  if (given("--loss")) solve.ik.loss = ParseLoss(flags.loss);
  if (given("--loss-scale-mm")) solve.ik.loss_scale_m = flags.loss_scale_mm * 1e-3;
  if (given("--prior-mm-per-rad"))
    solve.ik.rotation_prior_m_per_rad = flags.prior_mm_per_rad * 1e-3;
  if (given("--rest-prior-mm-per-rad"))
    solve.ik.rest_prior_m_per_rad = flags.rest_prior_mm_per_rad * 1e-3;
  if (given("--max-iterations")) solve.ik.max_iterations = flags.max_iterations;
  if (given("--first-frame-iterations"))
    solve.first_frame_max_iterations = flags.first_frame_iterations;
  return solve;
}

// A session solve: every IK flag with its shown default.
SolveOptions SessionSolveOptions(const SolveFlags& flags) {
  SolveOptions solve;
  solve.ik.loss = ParseLoss(flags.loss);
  solve.ik.loss_scale_m = flags.loss_scale_mm * 1e-3;
  solve.ik.rotation_prior_m_per_rad = flags.prior_mm_per_rad * 1e-3;
  solve.ik.rest_prior_m_per_rad = flags.rest_prior_mm_per_rad * 1e-3;
  solve.ik.max_iterations = flags.max_iterations;
  solve.first_frame_max_iterations = flags.first_frame_iterations;
  return solve;
}

void RunSolveLabFile(const SolveFlags& flags) {
  CheckInput(!flags.skeleton.empty(), "", "--skeleton", "a trial file needs --skeleton");
  CheckInput(!flags.out.empty(), "", "--out", "a trial file needs --out DIR");
  CheckInput(std::filesystem::is_regular_file(flags.skeleton), flags.skeleton, "", "no such file");
  LabSolveOptions options;
  options.method = flags.method;
  options.ik = SolveOptionsFromFlags(flags, Cgm1IkSolveOptions());
  options.chunk_frames = flags.chunk_frames;
  CheckOptions(options);
  const LabSolveSummary summary = SolveLabFile(flags.dir, flags.skeleton, flags.out, options);
  std::fputs(summary.warnings.c_str(), stderr);
  std::printf("solved %s\n%s", flags.dir.c_str(), summary.Format().c_str());
  std::printf("wrote %s\n", summary.angles_path.string().c_str());
  std::printf("wrote %s\n", summary.solved_path.string().c_str());
}

void PrintSolved(const SolveSessionSummary& summary);

void RunSolve(const SolveFlags& flags) {
  if (std::filesystem::is_regular_file(flags.dir)) return RunSolveLabFile(flags);
  const std::filesystem::path dir(flags.dir);
  CheckInput(std::filesystem::is_directory(dir), flags.dir, "", "no such session folder");
  SolveSessionOptions options;
  options.solve = SessionSolveOptions(flags);
  options.write_bvh = !flags.no_bvh;
  options.chunk_frames = flags.chunk_frames;
  CheckOptions(options);

  SolveProgress progress;
  int last_percent = -1;
  if (ShowProgress()) {
    progress = [&last_percent](int done, int total) {
      if (total <= 0) {  // a TRC's frame count is known at its end only
        if (done % 240 == 0) ProgressLine("solve: frame %d", done);
        return;
      }
      const int percent = 100 * done / total;
      if (percent == last_percent) return;
      last_percent = percent;
      ProgressLine("solve: frame %d / %d (%d %%)", done, total, percent);
    };
  }
  const SessionPaths paths(dir);
  const std::vector<SessionSubject> subjects = std::filesystem::exists(paths.session_toml())
                                                   ? ReadSessionToml(paths.session_toml()).subjects
                                                   : std::vector<SessionSubject>{};
  if (subjects.empty()) return PrintSolved(SolveSession(dir, options, progress));
  // Several subjects (docs/two_subjects.md): each one's columns into results/<name>/.
  for (const SessionSubject& s : subjects) {
    std::printf("subject %s\n", s.name.c_str());
    PrintSolved(SolveSessionSubject(dir, paths.subject_skeleton(s), s.prefix,
                                    paths.subject_results(s), options, progress));
  }
}

void PrintSolved(const SolveSessionSummary& summary) {
  ClearProgressLine();
  std::printf("solved %s\n", summary.markers_path.string().c_str());
  std::printf("%s", summary.solve.Format().c_str());
  if (!summary.solve.unmatched_markers.empty()) {
    std::string names;
    for (const std::string& n : summary.solve.unmatched_markers) names += " " + n;
    std::printf("skeleton markers without a trajectory:%s\n", names.c_str());
  }
  std::printf("wrote %s\n", summary.joints_path.string().c_str());
  if (!summary.bvh_path.empty()) std::printf("wrote %s\n", summary.bvh_path.string().c_str());
}

}  // namespace

void RegisterSolve(CLI::App& app) {
  auto flags = std::make_shared<SolveFlags>();
  CLI::App* cmd = app.add_subcommand(
      "solve",
      "Inverse kinematics: reads DIR/skeleton.toml and DIR/results/markers.c3d (or markers.trc),\n"
      "solves each frame's joint rotations (unit quaternions, Ceres), writes\n"
      "DIR/results/joints.csv and DIR/results/motion.bvh (centimetres, Y up).\n"
      "With a trial file (MOTION.c3d or .trc) and --skeleton (from calibrate-subject) and --out\n"
      "DIR: the calibrated model's kinematics, DIR/angles.csv and DIR/solved.c3d.");
  cmd->add_option("dir", flags->dir, "session folder, or a labelled trial file")->required();
  cmd->add_option("--skeleton", flags->skeleton, "trial file: the calibrated subject");
  cmd->add_option("--out", flags->out, "trial file: the output folder");
  cmd->add_option("--method", flags->method,
                  "trial file: direct (the model's per-frame frames, Plug-in Gait's) or ik (the "
                  "calibrated rigid skeleton fitted to each frame; the IK options above apply)")
      ->capture_default_str();
  cmd->add_option("--loss", flags->loss, "robust loss on marker residuals: none, huber, cauchy")
      ->capture_default_str();
  cmd->add_option("--loss-scale-mm", flags->loss_scale_mm, "scale of the robust loss, mm")
      ->capture_default_str();
  cmd->add_option(
         "--prior-mm-per-rad", flags->prior_mm_per_rad,
         "stiffness of the prior toward the rotations predicted from the previous frames, mm per "
         "radian")
      ->capture_default_str();
  cmd->add_option("--rest-prior-mm-per-rad", flags->rest_prior_mm_per_rad,
                  "stiffness of the prior toward the rest pose (undetermined rotations settle on "
                  "the smallest), mm per radian")
      ->capture_default_str();
  cmd->add_option("--max-iterations", flags->max_iterations, "iterations per frame")
      ->capture_default_str();
  cmd->add_option("--first-frame-iterations", flags->first_frame_iterations,
                  "iterations of the first solved frame")
      ->capture_default_str();
  cmd->add_flag("--no-bvh", flags->no_bvh, "do not write results/motion.bvh");
  cmd->add_option("--chunk-frames", flags->chunk_frames,
                  "frames read, solved and written at a time, of a session or a trial file "
                  "(memory grows with it, not with the take; the results do not depend on it; "
                  "docs/streaming.md)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([flags, cmd] {
    for (const char* name :
         {"--loss", "--loss-scale-mm", "--prior-mm-per-rad", "--rest-prior-mm-per-rad",
          "--max-iterations", "--first-frame-iterations"})
      if (cmd->get_option(name)->count() > 0) flags->given.insert(name);
    RunSolve(*flags);
  });
}

}  // namespace hamilton::app
