#include "core/io/marker_file.h"

#include <algorithm>
#include <set>

#include "core/error.h"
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

// The columns `keep` of t (metres, as C3dToTrajectories gives them).
MarkerTrajectories Columns(const MarkerTrajectories& t, const std::vector<int>& keep) {
  MarkerTrajectories out;
  out.rate_hz = t.rate_hz;
  out.first_frame = t.first_frame;
  for (int m : keep) out.labels.push_back(t.labels[m]);
  out.Resize(t.num_frames);
  for (int f = 0; f < t.num_frames; ++f)
    for (size_t j = 0; j < keep.size(); ++j) {
      const size_t i = t.Index(f, keep[j]);
      out.Set(f, static_cast<int>(j), t.positions[i], t.residuals[i], t.camera_masks[i]);
    }
  return out;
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

std::vector<std::string> C3dNonMarkerLabels(const C3dFile& file) {
  std::vector<std::string> labels;
  for (const char* type : {"ANGLES", "FORCES", "MOMENTS", "POWERS", "SCALARS", "REACTIONS"})
    if (const C3dParameter* p = file.Find("POINT", type))
      for (const std::string& label : p->Strings())
        if (!label.empty()) labels.push_back(label);
  return labels;
}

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
  const std::vector<std::string> non_markers = C3dNonMarkerLabels(out.c3d);
  const std::set<std::string> skip(non_markers.begin(), non_markers.end());
  for (int m = 0; m < all.num_markers(); ++m) {
    if (skip.count(all.labels[m]))
      out.other_points.push_back(all.labels[m]);
    else
      out.c3d_points.push_back(m);
  }
  out.trajectories = Columns(all, out.c3d_points);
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
