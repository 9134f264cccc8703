#pragma once
// Each subcommand lives in its own app/cmd_<name>.cpp and registers itself on the program's CLI11
// app. A subcommand binds its flags to the Options struct of a library function, validates paths,
// calls the function and prints its Summary. Errors: throw hamilton::InputError for bad input or
// usage (main prints it and exits 2); anything else is an internal failure (exit 1).

#include <filesystem>
#include <string>

#include <CLI/CLI.hpp>

#include "core/error.h"

namespace hamilton::app {

void RegisterSynth(CLI::App& app);            // app/cmd_synth.cpp
void RegisterCalibrate(CLI::App& app);        // app/cmd_calibrate.cpp
void RegisterCalibrateCamera(CLI::App& app);  // app/cmd_calibrate_camera.cpp
void RegisterReconstruct(CLI::App& app);      // app/cmd_reconstruct.cpp
void RegisterSolve(CLI::App& app);            // app/cmd_solve.cpp
void RegisterRun(CLI::App& app);              // app/cmd_run.cpp
void RegisterEvaluate(CLI::App& app);         // app/cmd_evaluate.cpp
void RegisterConvert(CLI::App& app);          // app/cmd_convert.cpp
void RegisterInfo(CLI::App& app);             // app/cmd_info.cpp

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
