#include "core/io/marker_file.h"

#include <algorithm>

#include "core/error.h"
#include "core/io/c3d_point_kinds.h"
#include "core/io/text_lines.h"
#include "core/io/trc.h"

namespace hamilton {

namespace {

bool IsC3dPath(const std::filesystem::path& path) {
  const std::string ext = ToLower(path.extension().string());
  if (ext == ".c3d") return true;
  if (ext == ".trc") return false;
  throw InputError(path.string(), "",
                   "unknown marker file type '" + ext + "' (expected .c3d or .trc)");
}

// The C3D as read with the markers' samples of `file.trajectories` in place.
C3dFile UpdatedC3d(const MarkerFile& file) {
  C3dFile c3d = file.c3d;
  const MarkerTrajectories& t = file.trajectories;
  const double unit = C3dPointMetresPerUnit(c3d);
  for (int f = 0; f < t.num_frames; ++f)
    for (int j = 0; j < t.num_markers(); ++j) {
      if (!t.Valid(f, j)) continue;
      C3dPoint& p = c3d.points[static_cast<size_t>(f) * c3d.num_points + file.c3d_points[j]];
      const Eigen::Vector3d v = t.At(f, j) / unit;
      p.x = static_cast<float>(v.x());
      p.y = static_cast<float>(v.y());
      p.z = static_cast<float>(v.z());
      if (!p.Valid() || t.residuals[t.Index(f, j)] == 0.0f) {
        p.residual = 0.0f;  // filled: the C3D convention
        p.camera_mask = 0;
      }
    }
  return c3d;
}

}  // namespace

MarkerFile ReadMarkerFile(const std::filesystem::path& path) {
  MarkerFile out;
  out.is_c3d = IsC3dPath(path);
  if (!out.is_c3d) {
    out.trajectories = ReadTrc(path);
    return out;
  }
  out.c3d = ReadC3d(path);
  MarkerTrajectories all;
  try {
    all = C3dToTrajectories(out.c3d);
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw InputError(path.string(), e.place(), "unsupported point units in POINT:UNITS");
  }
  // Markers are filled and filtered; Vicon's model outputs (angles, forces, segment frames, centre
  // of mass: core/io/c3d_point_kinds.h) are kept as they are.
  const std::vector<C3dPointKind> kinds = ClassifyC3dPoints(out.c3d);
  for (int m = 0; m < all.num_markers(); ++m) {
    if (kinds[m] == C3dPointKind::kMarker)
      out.c3d_points.push_back(m);
    else
      out.other_points.push_back(all.labels[m]);
  }
  out.trajectories = SelectMarkers(all, out.c3d_points);
  return out;
}

void WriteMarkerFile(const std::filesystem::path& path, const MarkerFile& file) {
  const bool to_c3d = IsC3dPath(path);
  if (!to_c3d) {
    WriteTrc(path, file.trajectories);
  } else if (file.is_c3d) {
    WriteC3d(path, UpdatedC3d(file));
  } else {
    WriteC3dTrajectories(path, file.trajectories);
  }
}

}  // namespace hamilton
