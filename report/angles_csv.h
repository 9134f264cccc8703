#pragma once
// results/angles.csv (DESIGN.md): `frame,time_s,` then one column per angle component in degrees,
// named `<angle>_x`, `_y`, `_z`; empty cells where a frame was not solved. Read here as charts, one
// per angle.

#include <filesystem>
#include <vector>

#include "report/report_data.h"

namespace hamilton::report {

// One chart per angle (columns grouped by the name before their last '_'), every frame up to
// `max_points` frames, else a min/max envelope of at most `max_points` points (chart_builder.h).
// Throws InputError naming the file and the line on bad input.
std::vector<Chart> ReadAnglesCsvCharts(const std::filesystem::path& path, double rate_hz,
                                       int max_points);

}  // namespace hamilton::report
