// results/calibration.toml (core/io/calibration_toml.h).
#include "core/io/calibration_toml.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/toml_util.h"

namespace hamilton {

using toml_util::Float;
using toml_util::Quote;
using toml_util::Table;

Histogram MakeHistogram(const std::vector<double>& samples, int bins) {
  CheckArgument(bins >= 1, "MakeHistogram: bins must be >= 1");
  Histogram histogram;
  if (samples.empty()) return histogram;
  const auto [low, high] = std::minmax_element(samples.begin(), samples.end());
  const double width = *high > *low ? (*high - *low) / bins : 1.0;
  if (*high == *low) bins = 1;
  for (int i = 0; i <= bins; ++i) histogram.edges.push_back(*low + i * width);
  histogram.counts.assign(bins, 0);
  for (double s : samples)
    ++histogram.counts[std::clamp(static_cast<int>((s - *low) / width), 0, bins - 1)];
  return histogram;
}

namespace {

std::string Ints(const std::vector<int>& values) {
  std::string out = "[";
  for (size_t i = 0; i < values.size(); ++i) out += (i ? ", " : "") + std::to_string(values[i]);
  return out + "]";
}

void WriteCamera(std::ostream& out, const CameraCalibrationFigures& camera) {
  out << "\n[[camera]]\nname = " << Quote(camera.name) << "\n";
  out << "points_used = " << camera.points_used << "\n";
  out << "rms_px = " << Float(camera.rms_px) << "\n";
  if (camera.mean_ray_error_mm)
    out << "mean_ray_error_mm = " << Float(*camera.mean_ray_error_mm) << "\n";
  if (!camera.coverage_png.empty()) out << "coverage_png = " << Quote(camera.coverage_png) << "\n";
}

void WriteWand(std::ostream& out, const CalibrationFigures& figures) {
  const Histogram& h = figures.wand_length_histogram;
  out << "\n[wand]\nlength_frames = " << figures.wand_length_frames << "\n";
  if (figures.wand_length_mean_mm)
    out << "length_mean_mm = " << Float(*figures.wand_length_mean_mm) << "\n";
  if (figures.wand_length_sd_mm)
    out << "length_sd_mm = " << Float(*figures.wand_length_sd_mm) << "\n";
  out << "histogram_edges_mm = " << toml_util::FloatArray(h.edges.data(), h.edges.size()) << "\n";
  out << "histogram_counts = " << Ints(h.counts) << "\n";
}

CameraCalibrationFigures ReadCamera(const Table& table) {
  CameraCalibrationFigures camera;
  camera.name = table.String("name");
  camera.points_used = static_cast<int>(table.Int("points_used"));
  camera.rms_px = table.Double("rms_px");
  camera.mean_ray_error_mm = table.OptionalDouble("mean_ray_error_mm");
  camera.coverage_png = table.OptionalString("coverage_png").value_or("");
  return camera;
}

void ReadWand(const Table& wand, CalibrationFigures* figures) {
  figures->wand_length_frames = static_cast<int>(wand.Int("length_frames"));
  figures->wand_length_mean_mm = wand.OptionalDouble("length_mean_mm");
  figures->wand_length_sd_mm = wand.OptionalDouble("length_sd_mm");
  Histogram& h = figures->wand_length_histogram;
  h.edges = wand.Doubles("histogram_edges_mm");
  for (int64_t count : wand.Ints("histogram_counts")) {
    if (count < 0) wand.Fail("histogram_counts", "expected counts >= 0");
    h.counts.push_back(static_cast<int>(count));
  }
  if (h.edges.size() != (h.counts.empty() ? 0 : h.counts.size() + 1))
    wand.Fail("histogram_edges_mm", "expected one edge more than histogram_counts has counts");
}

}  // namespace

void WriteCalibrationToml(const std::filesystem::path& path, const CalibrationFigures& figures) {
  CheckArgument(figures.method == "board" || figures.method == "wand",
                "WriteCalibrationToml: method must be \"board\" or \"wand\"");
  const Histogram& h = figures.wand_length_histogram;
  CheckArgument(h.edges.size() == (h.counts.empty() ? 0 : h.counts.size() + 1),
                "WriteCalibrationToml: the histogram needs one edge more than counts");
  std::ostringstream out;
  out << "# hamilton calibrate: how well each camera was fitted (docs/formats.md)\n";
  out << "[calibration]\nmethod = " << Quote(figures.method) << "\n";
  out << "rms_px = " << Float(figures.rms_px) << "\n";
  if (figures.method == "wand") WriteWand(out, figures);
  for (const CameraCalibrationFigures& camera : figures.cameras) WriteCamera(out, camera);
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

CalibrationFigures ReadCalibrationToml(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table document = toml_util::ParseFile(path);
  const Table root(document, file, "");
  CalibrationFigures figures;
  const Table calibration = root.SubTable("calibration");
  figures.method = calibration.String("method");
  if (figures.method != "board" && figures.method != "wand")
    calibration.Fail("method", "expected \"board\" or \"wand\"");
  figures.rms_px = calibration.Double("rms_px");
  if (const std::optional<Table> wand = root.OptionalSubTable("wand")) ReadWand(*wand, &figures);
  for (const Table& camera : toml_util::TablesOf(root, "camera"))
    figures.cameras.push_back(ReadCamera(camera));
  return figures;
}

}  // namespace hamilton
