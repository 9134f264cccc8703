#pragma once
// Each subcommand lives in its own app/cmd_<name>.cpp and registers itself on the program's CLI11
// app. A subcommand binds its flags to the Options struct of a library function, validates paths,
// calls the function and prints its Summary. Errors: throw hamilton::InputError for bad input or
// usage (main prints it and exits 2); anything else is an internal failure (exit 1).

#include <CLI/CLI.hpp>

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

// True when stderr is a terminal: long stages show progress only then.
bool ShowProgress();

}  // namespace hamilton::app
