// The Calibration section's figures (report/calibration_figures.h).
#include "report/calibration_figures.h"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "core/io/calibration_toml.h"
#include "report/format.h"
#include "report/json_writer.h"

namespace hamilton::report {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> CameraRow(const CameraCalibrationFigures& camera, const Rig* rig) {
  std::string fx = "-", fy = "-", distortion = "-";
  if (const std::optional<int> index = rig ? rig->Find(camera.name) : std::nullopt) {
    const Camera& c = rig->cameras[*index];
    fx = Format("%.2f", c.fx());
    fy = Format("%.2f", c.fy());
    distortion.clear();
    for (int i = 0; i < c.num_distortion; ++i)
      distortion += (i ? ", " : "") + Format("%.4g", c.intrinsics[kK1 + i]);
    if (distortion.empty()) distortion = "none";
  }
  return {camera.name,
          std::to_string(camera.points_used),
          Format("%.4f", camera.rms_px),
          camera.mean_ray_error_mm ? Format("%.3f", *camera.mean_ray_error_mm) : "-",
          fx,
          fy,
          distortion};
}

Chart WandLengthChart(const CalibrationFigures& figures) {
  const Histogram& h = figures.wand_length_histogram;
  Chart chart;
  chart.title = "Wand length, triangulated per frame (" +
                std::to_string(figures.wand_length_frames) + " frames)";
  chart.unit = "frames";
  chart.x_unit = "mm";
  chart.bars = true;
  chart.names = {"frames"};
  chart.series.emplace_back();
  for (size_t i = 0; i < h.counts.size(); ++i) {
    chart.time_s.push_back(static_cast<float>(0.5 * (h.edges[i] + h.edges[i + 1])));
    chart.series[0].push_back(static_cast<float>(h.counts[i]));
  }
  return chart;
}

std::string ReadBase64(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  return Base64(bytes);
}

void AddCoverage(const fs::path& dir, const CalibrationFigures& figures, Section* section) {
  const std::string what = figures.method == "wand" ? "wand centroids used" : "board corners";
  for (const CameraCalibrationFigures& camera : figures.cameras) {
    if (camera.coverage_png.empty()) continue;
    const fs::path png = dir / camera.coverage_png;
    if (!fs::is_regular_file(png)) {
      section->notes.push_back("Coverage picture " + camera.coverage_png + " is missing.");
      continue;
    }
    section->images.push_back({camera.name + ": " + what, ReadBase64(png)});
  }
}

}  // namespace

void AddCalibrationFigures(const fs::path& dir, const Rig* rig, Section* section) {
  const fs::path file = dir / "results" / "calibration.toml";
  if (!fs::exists(file)) {
    section->notes.push_back(
        "No results/calibration.toml: the per-camera figures are written by hamilton calibrate.");
    return;
  }
  const CalibrationFigures figures = ReadCalibrationToml(file);
  std::string note = "Calibrated from the " + figures.method + ", RMS reprojection error " +
                     Format("%.4f px", figures.rms_px);
  if (figures.wand_length_mean_mm && figures.wand_length_sd_mm)
    note += "; wand length " + Format("%.3f", *figures.wand_length_mean_mm) + " mm mean, " +
            Format("%.3f", *figures.wand_length_sd_mm) + " mm sd";
  section->notes.push_back(note + " (results/calibration.toml).");
  Table table{"Calibration per camera (results/calibration.toml)",
              {"camera", "points used", "RMS (px)", "mean ray error (mm)", "fx (px)", "fy (px)",
               "distortion"},
              {}};
  for (const CameraCalibrationFigures& camera : figures.cameras)
    table.rows.push_back(CameraRow(camera, rig));
  section->tables.push_back(table);
  if (!figures.wand_length_histogram.counts.empty())
    section->charts.push_back(WandLengthChart(figures));
  AddCoverage(dir, figures, section);
}

}  // namespace hamilton::report
