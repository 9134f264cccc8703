// The `hamilton` program: one subcommand per file (app/cmd_*.cpp), each a thin shell over a library
// function. Exit status: 0 done, 2 bad input or usage, 1 internal failure.
#include <unistd.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <exception>
#include <iostream>
#include <mutex>
#include <string>

#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "core/error.h"

namespace hamilton::app {

bool ShowProgress() { return isatty(STDERR_FILENO) != 0; }

namespace {
std::mutex progress_mutex;
int progress_length = 0;  // characters of the progress line on screen, guarded by progress_mutex
}  // namespace

void ProgressLine(const char* format, ...) {
  if (!ShowProgress()) return;
  char text[256];
  va_list arguments;
  va_start(arguments, format);
  const int n = std::vsnprintf(text, sizeof(text), format, arguments);
  va_end(arguments);
  if (n < 0) return;
  const int length = std::min(n, static_cast<int>(sizeof(text)) - 1);
  const std::lock_guard<std::mutex> lock(progress_mutex);
  std::fprintf(stderr, "\r%s%*s", text, std::max(0, progress_length - length), "");
  std::fflush(stderr);
  progress_length = std::max(progress_length, length);
}

void ClearProgressLine() {
  if (!ShowProgress()) return;
  const std::lock_guard<std::mutex> lock(progress_mutex);
  if (progress_length == 0) return;
  std::fprintf(stderr, "\r%*s\r", progress_length, "");
  std::fflush(stderr);
  progress_length = 0;
}

CLI::Option* AddDistortionOption(CLI::App* cmd, int* value, const std::string& description) {
  return cmd->add_option("--distortion", *value, description + ": 0, 4, 5 or 8")
      ->capture_default_str()
      ->check(CLI::IsMember({0, 4, 5, 8}));
}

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
  RegisterCalibrateSubject(app);
  RegisterSolve(app);
  RegisterRun(app);
  RegisterEvaluate(app);
  RegisterConvert(app);
  RegisterInfo(app);
  RegisterBatch(app);
  RegisterFill(app);
  RegisterFilter(app);
  RegisterReport(app);
  RegisterView(app);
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
