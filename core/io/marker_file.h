#pragma once
// A lab's labelled marker file (C3D or TRC, by extension) read for editing and written back with
// only its markers changed: what `hamilton fill` and `hamilton filter` work on. A C3D keeps
// everything else as the reader gave it (analog data, events, every parameter group, and the
// points that are not markers: those POINT:ANGLES, FORCES, MOMENTS, POWERS, SCALARS or REACTIONS
// list, as Vicon writes model outputs), its storage (integer or float), processor type and units.

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/c3d.h"
#include "core/trajectories.h"

namespace hamilton {

struct MarkerFile {
  bool is_c3d = false;
  C3dFile c3d;  // the file as read (C3D only)
  MarkerTrajectories
      trajectories;             // the markers, metres (C3D: in point order, other points left out)
  std::vector<int> c3d_points;  // C3D point index of each trajectory
  std::vector<std::string> other_points;  // C3D points that are not markers (kept as they are)
};

// Reads IN (.c3d or .trc in any case); InputError naming the file otherwise or for bad content.
MarkerFile ReadMarkerFile(const std::filesystem::path& path);

// Writes `file` to OUT (.c3d or .trc, which need not be IN's type): a C3D read from a C3D is the
// file as read with the markers' samples replaced (positions in POINT:UNITS; residual 0 where the
// trajectories say filled, the read residual elsewhere; missing samples stay missing), otherwise
// the trajectories alone. Written atomically. InputError for another extension.
void WriteMarkerFile(const std::filesystem::path& path, const MarkerFile& file);

}  // namespace hamilton
