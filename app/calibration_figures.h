#pragma once
// results/calibration.toml and the coverage pictures of `hamilton calibrate` (and `hamilton run`):
// the per-camera figures of a board or wand calibration summary (core/io/calibration_toml.h).

#include <filesystem>

#include "calib/calibrate_rig.h"
#include "calib/wand/calibrate_wand.h"
#include "core/rig.h"

namespace hamilton::app {

// Bins of the wand-length histogram in results/calibration.toml.
inline constexpr int kWandLengthBins = 30;

// Writes results/wand_coverage_<camera>.png per calibrated camera and results/calibration.toml.
void WriteWandCalibrationFigures(const std::filesystem::path& dir, const Rig& rig,
                                 const WandCalibrationSummary& summary);

// Writes results/board_coverage_<camera>.png (every corner of calibration/<camera>.corners.csv,
// outliers included; the floor view is not drawn) for each camera whose corners file exists, and
// results/calibration.toml.
void WriteBoardCalibrationFigures(const std::filesystem::path& dir, const Rig& rig,
                                  const RigCalibrationSummary& summary);

}  // namespace hamilton::app
