#include "core/io/markers_io.h"

#include <string>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/c3d_point_kinds.h"
#include "core/io/text_lines.h"
#include "core/io/trc.h"

namespace hamilton {

MarkerTrajectories ReadMarkerTrajectories(const std::filesystem::path& path) {
  const std::string ext = ToLower(path.extension().string());
  if (ext == ".c3d") return ReadC3dTrajectories(path);
  if (ext == ".trc") return ReadTrc(path);
  throw InputError(path.string(), "",
                   "unknown marker file type '" + ext + "' (expected .c3d or .trc)");
}

MarkerTrajectories ReadMarkersOnly(const std::filesystem::path& path) {
  if (ToLower(path.extension().string()) != ".c3d") return ReadMarkerTrajectories(path);
  const C3dFile file = ReadC3d(path);
  return SelectMarkers(C3dToTrajectories(file), C3dMarkerIndices(file));
}

}  // namespace hamilton
