// capture/<camera>.csv: 2D marker centroids, header `frame,x,y,radius` (docs/formats.md).

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/centroid_stream.h"
#include "core/io/csv.h"
#include "core/io/text_io.h"

namespace hamilton {

CameraCentroids ReadCentroidCsv(const std::filesystem::path& path, int num_frames) {
  CheckArgument(num_frames >= 0, "ReadCentroidCsv: num_frames must not be negative");
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(path.string(), text);
  // The radius column may be absent altogether, or empty in a row.
  const size_t columns = reader.ReadHeader({"frame", "x", "y", "radius"}, /*optional_last=*/true);
  CameraCentroids result;
  result.frames.resize(num_frames);
  const long long max_frame = num_frames > 0 ? num_frames - 1LL : 10000000LL;
  while (reader.Next()) {
    reader.ExpectFields(columns);
    const long long frame = reader.Int(0, "frame", 0, max_frame);
    if (frame >= static_cast<long long>(result.frames.size())) result.frames.resize(frame + 1);
    Centroid centroid;
    centroid.pixel.x() = reader.Double(1, "x");
    centroid.pixel.y() = reader.Double(2, "y");
    if (columns == 4 && !reader.field(3).empty()) {
      centroid.radius = reader.Double(3, "radius");
      if (centroid.radius < 0.0)
        reader.Fail("radius must not be negative (leave it empty instead)");
    }
    result.frames[frame].push_back(centroid);
  }
  return result;
}

void WriteCentroidCsv(const std::filesystem::path& path, const CameraCentroids& centroids) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    std::string buffer = "frame,x,y,radius\n";
    AppendCentroidRows(0, centroids, &buffer, out);
    out << buffer;
  });
}

}  // namespace hamilton
