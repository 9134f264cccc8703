// The `hamilton` program: one subcommand per file (app/cmd_*.cpp), each a thin shell over a library
// function. Exit status: 0 done, 2 bad input or usage, 1 internal failure.
#include <unistd.h>

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "core/error.h"

namespace hamilton::app {

bool ShowProgress() { return isatty(STDERR_FILENO) != 0; }

}  // namespace hamilton::app

int main(int argc, char** argv) {
  using namespace hamilton::app;
  CLI::App app{
      "Hamilton: optical marker motion capture, from camera centroids to labelled 3D markers and\n"
      "quaternion joint rotations. Run `hamilton SUBCOMMAND --help` for each subcommand."};
  app.require_subcommand(1);
  RegisterSynth(app);
  RegisterCalibrate(app);
  RegisterCalibrateCamera(app);
  RegisterReconstruct(app);
  RegisterSolve(app);
  RegisterRun(app);
  RegisterEvaluate(app);
  RegisterConvert(app);
  RegisterInfo(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const hamilton::InputError& e) {
    std::cerr << "hamilton: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "hamilton: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
