#pragma once
// `hamilton view FILE`: the 3D viewer for one C3D, TRC or BVH file (kind from the extension).
// C3D: the markers, and the points listed in POINT:ANGLES (Plug-in Gait's joint angles, degrees)
// as curves instead of markers; POINT:FORCES, MOMENTS, POWERS and SCALARS are left out of the 3D.
// TRC: the markers. BVH: the skeleton, turned from Y up to Z up; BVH declares no unit, so it is
// drawn in centimetres when the rest pose is taller than 3 units, else in metres.

#include <filesystem>

#include "report/report_data.h"

namespace hamilton::report {

struct FileViewOptions {
  int chart_points = 2000;  // points per series of an angle chart (the 3D keeps all frames)
  int status_bins = 1500;   // time bins of the marker x time picture

  std::string Check() const;
};

// Throws InputError naming the file for an unknown extension or a malformed file.
Report CollectFileView(const std::filesystem::path& path, const FileViewOptions& options = {});

}  // namespace hamilton::report
