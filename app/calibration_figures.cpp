// results/calibration.toml and the coverage pictures (app/calibration_figures.h).
#include "app/calibration_figures.h"

#include <string>
#include <vector>

#include "core/io/calibration_toml.h"
#include "core/io/text_io.h"
#include "core/session.h"

namespace hamilton::app {

namespace fs = std::filesystem;

void WriteWandCalibrationFigures(const fs::path& dir, const Rig& rig,
                                 const WandCalibrationSummary& summary) {
  const SessionPaths paths(dir);
  CalibrationFigures figures;
  figures.method = "wand";
  figures.rms_px = summary.rms_px;
  if (summary.wand_length_frames > 0) {
    figures.wand_length_mean_mm = summary.wand_length_mean_mm;
    figures.wand_length_sd_mm = summary.wand_length_sd_mm;
  }
  figures.wand_length_frames = summary.wand_length_frames;
  figures.wand_length_histogram = MakeHistogram(summary.wand_length_samples_mm, kWandLengthBins);
  for (const WandCameraSummary& camera : summary.cameras) {
    const std::optional<int> index = rig.Find(camera.name);
    if (!index) continue;
    const std::string png = "results/wand_coverage_" + camera.name + ".png";
    WriteWandCoveragePng(paths.root / png, rig.cameras[*index], camera.pixels);
    figures.cameras.push_back(
        {camera.name, camera.points_used, camera.rms_px, camera.mean_ray_error_mm, png});
  }
  WriteCalibrationToml(paths.results() / "calibration.toml", figures);
}

void WriteBoardCalibrationFigures(const fs::path& dir, const Rig& rig,
                                  const RigCalibrationSummary& summary) {
  const SessionPaths paths(dir);
  CalibrationFigures figures;
  figures.method = "board";
  figures.rms_px = summary.rms_px;
  for (const CameraCalibrationSummary& camera : summary.cameras) {
    CameraCalibrationFigures out{camera.name, camera.num_observations, camera.rms_px, {}, ""};
    const std::optional<int> index = rig.Find(camera.name);
    const fs::path corners_csv = paths.calibration_corners(camera.name);
    if (index && fs::exists(corners_csv)) {
      std::vector<Eigen::Vector2d> pixels;
      for (const auto& frame : ReadCornersCsv(corners_csv).frames)
        for (const CornerObservation& corner : frame) pixels.push_back(corner.pixel);
      out.coverage_png = "results/board_coverage_" + camera.name + ".png";
      WriteWandCoveragePng(paths.root / out.coverage_png, rig.cameras[*index], pixels);
    }
    figures.cameras.push_back(out);
  }
  WriteCalibrationToml(paths.results() / "calibration.toml", figures);
}

}  // namespace hamilton::app
