// hamilton view FILE: the report's 3D viewer for one C3D, TRC or BVH file, written to one HTML
// page (--out, or a temporary file whose path is printed) and opened with xdg-open when there is
// one, unless --no-open.
#include <spawn.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "app/commands.h"
#include "report/file_view.h"
#include "report/report_html.h"

extern char** environ;

namespace hamilton::app {

namespace fs = std::filesystem;

namespace {

struct ViewArgs {
  fs::path file;
  fs::path out;
  bool no_open = false;
  report::FileViewOptions options;
};

// `name` found in a folder of $PATH, or an empty path.
fs::path FindOnPath(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  std::string folder;
  while (std::getline(folders, folder, ':'))
    if (!folder.empty() && access((fs::path(folder) / name).c_str(), X_OK) == 0)
      return fs::path(folder) / name;
  return {};
}

// Starts `xdg-open page` without a shell and without waiting for the browser.
bool OpenInBrowser(const fs::path& page) {
  const fs::path opener = FindOnPath("xdg-open");
  if (opener.empty()) return false;
  const std::string program = opener.string();
  const std::string target = page.string();
  char* argv[] = {const_cast<char*>(program.c_str()), const_cast<char*>(target.c_str()), nullptr};
  pid_t pid = 0;
  return posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv, environ) == 0;
}

fs::path DefaultOut(const fs::path& file) {
  return fs::temp_directory_path() /
         ("hamilton-view-" + file.stem().string() + "-" + std::to_string(getpid()) + ".html");
}

void View(const ViewArgs& args) {
  CheckOptions(args.options);
  const fs::path out = args.out.empty() ? DefaultOut(args.file) : args.out;
  const fs::path web = ReportWebDir();
  report::WriteReportHtml(out, report::CollectFileView(args.file, args.options), web);
  std::printf("view         %.1f MB -> %s\n", fs::file_size(out) / 1e6, out.string().c_str());
  if (!args.no_open && !OpenInBrowser(fs::absolute(out)))
    std::printf("             (no xdg-open: open the file in a browser)\n");
}

}  // namespace

void RegisterView(CLI::App& app) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view",
      "Show a C3D, TRC or BVH file in the report's 3D viewer: markers (a BVH: its skeleton), and\n"
      "a C3D's POINT:ANGLES (Plug-in Gait angles) as curves. Writes one HTML page that opens\n"
      "from disk with no network.");
  cmd->add_option("FILE", args->file, "a .c3d, .trc or .bvh file")->required();
  cmd->add_option("--out", args->out, "the page to write (default: a temporary file, printed)");
  cmd->add_flag("--no-open", args->no_open, "do not open the page in a browser");
  cmd->callback([args] { View(*args); });
}

}  // namespace hamilton::app
