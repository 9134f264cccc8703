// hamilton report DIR: DIR/results/report/index.html, one self-contained page (report/), with the
// figures of `hamilton evaluate --json` when DIR/truth exists. Also the report step of `hamilton
// run` (WriteSessionReport) and where the page's JavaScript is found (ReportWebDir).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "app/commands.h"
#include "report/report_html.h"
#include "report/session_report.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton::app {

namespace fs = std::filesystem;

fs::path ReportWebDir() {
  if (const char* env = std::getenv("HAMILTON_REPORT_WEB")) return env;
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  const fs::path bin = error ? fs::path(".") : exe.parent_path();
  for (const fs::path& candidate :
       {bin / "report_web", bin / ".." / "share" / "hamilton" / "report_web"})
    if (fs::is_regular_file(candidate / "report.js")) return candidate;
  throw std::runtime_error(
      "the report's JavaScript (report.js, report.css) is not in " + (bin / "report_web").string() +
      " nor in " + (bin / ".." / "share" / "hamilton" / "report_web").string() +
      ": build the hamilton target with node and npm installed (scripts/install-deps.sh), or set "
      "HAMILTON_REPORT_WEB to the folder that holds them");
}

fs::path WriteSessionReport(const fs::path& dir, report::ReportOptions options) {
  if (fs::is_directory(SessionPaths(dir).truth())) {
    try {
      const SessionEvaluation evaluation = EvaluateSessionDir(dir);
      options.evaluation_json = EvaluationToJson(evaluation);
      const auto floats = [](const std::vector<double>& values) {
        return std::vector<float>(values.begin(), values.end());
      };
      if (evaluation.reconstruction)
        options.truth_marker_error_mm = floats(evaluation.reconstruction->marker_rmse_per_frame_mm);
      if (evaluation.solve)
        options.truth_joint_angle_error_deg =
            floats(evaluation.solve->joint_angle_rmse_per_frame_deg);
    } catch (const InputError& e) {
      options.evaluation_note = std::string("The evaluation failed: ") + e.what();
    }
  }
  const fs::path web = ReportWebDir();
  const report::Report report = report::CollectSessionReport(dir, options);
  const fs::path out = SessionPaths(dir).results() / "report" / "index.html";
  report::WriteReportHtml(out, report, web);
  return out;
}

void RegisterReport(CLI::App& app) {
  struct Args {
    fs::path dir;
    report::ReportOptions options;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "Write DIR/results/report/index.html: one page that opens from disk with no network, with\n"
      "the session, calibration, reconstruction and solve (and, for a synthetic session, the\n"
      "figures against truth/) as tables and charts, and a 3D viewer of markers, skeleton and\n"
      "cameras. `hamilton run` writes it too.");
  cmd->add_option("DIR", args->dir, "session folder")->required();
  cmd->add_option("--chart-points", args->options.take.chart_points,
                  "points per series of the charts: every frame up to this many, else a min/max "
                  "envelope (peaks kept)")
      ->capture_default_str();
  cmd->add_option("--scene-frames", args->options.take.scene_max_frames,
                  "frames of the 3D view at most: a longer take is shown at every k-th frame "
                  "(the page says so); the charts and tables use every frame")
      ->capture_default_str();
  cmd->callback([args] {
    CheckOptions(args->options);
    const auto start = std::chrono::steady_clock::now();
    const fs::path out = WriteSessionReport(args->dir, args->options);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("report       %.1f MB, %.2f s -> %s\n", fs::file_size(out) / 1e6, seconds,
                out.string().c_str());
  });
}

}  // namespace hamilton::app
