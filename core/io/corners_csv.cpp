// calibration/<camera>.corners.csv: detected board corners, header `frame,corner_id,x,y`.

#include <algorithm>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/io/text_io.h"

namespace hamilton {

CameraCorners ReadCornersCsv(const std::filesystem::path& path, int num_frames) {
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(path.string(), text);
  reader.ReadHeader({"frame", "corner_id", "x", "y"});
  // Without a frame count, frames up to 10 million (11 hours at 240 Hz): a corrupt frame number
  // must not allocate gigabytes.
  const long long max_frame = num_frames > 0 ? num_frames - 1LL : 10000000LL;
  CameraCorners result;
  if (num_frames > 0) result.frames.resize(num_frames);
  while (reader.Next()) {
    reader.ExpectFields(4);
    const long long frame = reader.Int(0, "frame", 0, max_frame);
    CornerObservation corner;
    corner.corner_id = static_cast<int>(reader.Int(1, "corner_id", 0, 1000000000LL));
    corner.pixel.x() = reader.Double(2, "x");
    corner.pixel.y() = reader.Double(3, "y");
    if (static_cast<size_t>(frame) >= result.frames.size()) result.frames.resize(frame + 1);
    result.frames[frame].push_back(corner);
  }
  return result;
}

void WriteCornersCsv(const std::filesystem::path& path, const CameraCorners& corners) {
  std::string buffer = "frame,corner_id,x,y\n";
  for (size_t frame = 0; frame < corners.frames.size(); ++frame) {
    for (const CornerObservation& c : corners.frames[frame]) {
      csv::AppendInt(buffer, static_cast<long long>(frame));
      buffer += ',';
      csv::AppendInt(buffer, c.corner_id);
      buffer += ',';
      csv::AppendDouble(buffer, c.pixel.x());
      buffer += ',';
      csv::AppendDouble(buffer, c.pixel.y());
      buffer += '\n';
    }
  }
  WriteFileAtomically(path, [&](std::ostream& out) { out << buffer; });
}

}  // namespace hamilton
