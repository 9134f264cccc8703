#pragma once
// Each subcommand lives in its own app/cmd_<name>.cpp and registers itself on the program's CLI11
// app. A subcommand binds its flags to the Options struct of a library function, validates paths,
// calls the function and prints its Summary. Errors: throw hamilton::InputError for bad input or
// usage (main prints it and exits 2); anything else is an internal failure (exit 1).

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"
#include "report/session_report.h"

namespace hamilton::app {

void RegisterSynth(CLI::App& app);             // app/cmd_synth.cpp
void RegisterCalibrate(CLI::App& app);         // app/cmd_calibrate.cpp
void RegisterCalibrateCamera(CLI::App& app);   // app/cmd_calibrate_camera.cpp
void RegisterReconstruct(CLI::App& app);       // app/cmd_reconstruct.cpp
void RegisterCalibrateSubject(CLI::App& app);  // app/cmd_calibrate_subject.cpp
void RegisterSolve(CLI::App& app);             // app/cmd_solve.cpp
void RegisterRun(CLI::App& app);               // app/cmd_run.cpp
void RegisterEvaluate(CLI::App& app);          // app/cmd_evaluate.cpp
void RegisterConvert(CLI::App& app);           // app/cmd_convert.cpp
void RegisterInfo(CLI::App& app);              // app/cmd_info.cpp
void RegisterBatch(CLI::App& app);             // app/cmd_batch.cpp

// The flags of `hamilton calibrate` that the wand calibration honours too.
struct WandCalibrateFlags {
  int threads = 2;
  double huber_px = 1.5;
  double outlier_sigmas = 5.0;
  int max_iterations = 200;
};

// Calibrates DIR's rig from its wand take (app/cmd_calibrate.cpp), with board intrinsics first
// when the session also has a board take; writes rig.toml and the coverage pictures; prints the
// summary (one line when `quiet`). Returns the calibration's seconds.
double CalibrateWandTake(const std::filesystem::path& dir, const WandCalibrateFlags& flags,
                         bool quiet);
void RegisterFill(CLI::App& app);    // app/cmd_fill.cpp
void RegisterFilter(CLI::App& app);  // app/cmd_filter.cpp
void RegisterReport(CLI::App& app);  // app/cmd_report.cpp
void RegisterView(CLI::App& app);    // app/cmd_view.cpp

// The folder holding the report's report.js and report.css (app/cmd_report.cpp):
// $HAMILTON_REPORT_WEB when set, else report_web/ beside the hamilton binary (where the build puts
// it), else
// ../share/hamilton/report_web/ from it. Throws std::runtime_error saying where it looked.
std::filesystem::path ReportWebDir();
// Writes DIR/results/report/index.html (with the evaluation's figures when DIR/truth exists) and
// returns its path (app/cmd_report.cpp).
std::filesystem::path WriteSessionReport(const std::filesystem::path& dir,
                                         report::ReportOptions options = {});

// True when stderr is a terminal: long stages show progress only then.
bool ShowProgress();

// When ShowProgress(): rewrites the progress line on stderr with the printf-style text (padded
// to blank out a longer previous line) and flushes. Nothing otherwise. Safe from any thread.
void ProgressLine(const char* format, ...) __attribute__((format(printf, 1, 2)));

// When ShowProgress() and a progress line is shown: blanks it and returns to its start.
void ClearProgressLine();

// Throws InputError("", "options", problem) when `options.Check()` names a problem.
template <class O>
void CheckOptions(const O& options) {
  const std::string problem = options.Check();
  CheckInput(problem.empty(), "", "options", problem);
}

// --distortion N, N one of 0, 4, 5 or 8, into *value (its value the default shown); the help says
// "<description>: 0, 4, 5 or 8".
CLI::Option* AddDistortionOption(
    CLI::App* cmd, int* value,
    const std::string& description = "distortion coefficients per camera");

}  // namespace hamilton::app
