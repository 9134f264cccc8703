#pragma once
// The Calibration section's figures from results/calibration.toml (core/io/calibration_toml.h):
// per camera points used, RMS reprojection error, mean ray error (wand), focal length and
// distortion (rig.toml); the wand-length histogram; each camera's coverage picture, inlined.

#include <filesystem>

#include "core/rig.h"
#include "report/report_data.h"

namespace hamilton::report {

// Adds a table, for a wand a histogram chart, and one image per coverage picture to `section`;
// a note when the file or a picture is missing. `rig` may be null (no rig.toml). Throws
// InputError for a malformed calibration.toml.
void AddCalibrationFigures(const std::filesystem::path& session_dir, const Rig* rig,
                           Section* section);

}  // namespace hamilton::report
