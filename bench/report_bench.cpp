// The report's speed bar on a long take: a 10-minute 240 Hz take of 50 markers (144,000 frames,
// 7.2 M samples, with gaps and filled runs) written as a session folder, then
//  1. `report`: CollectSessionReport + WriteReportHtml, the work of `hamilton report DIR` (bar: <
//  10 s);
//  2. the page in headless Chromium: from navigation to window.__hamiltonReady (bar: < 5 s), by
//     bench/report_page_bench.mjs, when node and /usr/bin/chromium are there.
// Run: cmake --build build --target report_bench hamilton && ./build/bench/report_bench
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <string>

#include <CLI/CLI.hpp>

#include "core/io/c3d.h"
#include "core/io/text_io.h"
#include "report/report_html.h"
#include "report/session_report.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Markers on circles of different radii and speeds about a walking path; every marker misses
// 24 frames out of each 2,400 (at a different phase) and has 12 filled ones.
MarkerTrajectories LongTake(int markers, int frames, double rate_hz) {
  MarkerTrajectories take;
  take.rate_hz = rate_hz;
  take.first_frame = 1;
  for (int m = 0; m < markers; ++m) take.labels.push_back("M" + std::to_string(m + 1));
  take.Resize(frames);
  for (int f = 0; f < frames; ++f) {
    const double t = f / rate_hz;
    const Eigen::Vector3d body(2.0 * std::sin(0.1 * t), 1.5 * std::cos(0.07 * t), 0.0);
    for (int m = 0; m < markers; ++m) {
      const int phase = (f + 97 * m) % 2400;
      if (phase < 24) continue;
      const double a = 2 * std::numbers::pi * (0.5 + 0.02 * m) * t + m;
      const Eigen::Vector3d offset(0.2 * std::cos(a), 0.2 * std::sin(a), 0.1 + 1.6 * m / markers);
      take.Set(f, m, body + offset, phase < 36 ? 0.0f : 0.0004f + 0.0001f * std::sin(a));
    }
  }
  return take;
}

void WriteSession(const fs::path& dir, const MarkerTrajectories& take) {
  fs::remove_all(dir);
  SessionConfig session;
  session.name = "report_bench";
  session.rate_hz = take.rate_hz;
  session.frames = take.num_frames;
  session.cameras = {"cam_01"};
  WriteSessionToml(dir / "session.toml", session);
  WriteC3dTrajectories(dir / "results" / "markers.c3d", take);
}

}  // namespace
}  // namespace hamilton

int main(int argc, char** argv) {
  using namespace hamilton;
  CLI::App app{
      "The HTML report's speed on a long take (see the comment of bench/report_bench.cpp)."};
  double minutes = 10.0;
  int markers = 50;
  double rate_hz = 240.0;
  fs::path dir = fs::temp_directory_path() / "hamilton_report_bench";
  app.add_option("--minutes", minutes)->capture_default_str();
  app.add_option("--markers", markers)->capture_default_str();
  app.add_option("--rate", rate_hz)->capture_default_str();
  app.add_option("--dir", dir, "session folder to write")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const int frames = static_cast<int>(std::lround(minutes * 60.0 * rate_hz));
  WriteSession(dir, LongTake(markers, frames, rate_hz));
  std::printf("take         %d markers x %d frames at %g Hz (%.1f M samples) in %s\n", markers,
              frames, rate_hz, markers * static_cast<double>(frames) / 1e6, dir.c_str());

  const auto start = std::chrono::steady_clock::now();
  const report::Report report = report::CollectSessionReport(dir);
  const double collect_s = Seconds(start);
  const fs::path page = dir / "results" / "report" / "index.html";
  report::WriteReportHtml(page, report, HAMILTON_REPORT_WEB_DIR);
  const double total_s = Seconds(start);
  std::printf("report       %.2f s (collect %.2f s, write %.2f s), %.1f MB (bar: < 10 s)\n",
              total_s, collect_s, total_s - collect_s, fs::file_size(page) / 1e6);

  std::fflush(stdout);
  const std::string command = std::string("node ") + HAMILTON_SOURCE_DIR +
                              "/bench/report_page_bench.mjs " + HAMILTON_REPORT_NODE_MODULES + " " +
                              page.string();
  return std::system(command.c_str()) == 0 ? 0 : 1;
}
