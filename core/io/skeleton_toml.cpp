// skeleton.toml: segments and markers of a subject (docs/formats.md).

#include <sstream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/text_io.h"
#include "core/io/toml_util.h"

namespace hamilton {

namespace {

using toml_util::Table;
using toml_util::TablesOf;

Eigen::Vector3d Vector3(const Table& table, std::string_view key) {
  const std::vector<double> v = table.Doubles(key);
  if (v.size() != 3) table.Fail(key, "expected [x, y, z] in metres");
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

}  // namespace

Skeleton ReadSkeletonToml(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table document = toml_util::ParseFile(path);
  const Table root(document, file, "");
  Skeleton skeleton;
  if (const std::optional<Table> header = root.OptionalSubTable("skeleton"))
    skeleton.name = header->OptionalString("name").value_or("");

  for (const Table& table : TablesOf(root, "segment")) {
    Segment segment;
    segment.name = table.String("name");
    if (segment.name.empty()) table.Fail("name", "segment names must not be empty");
    if (skeleton.FindSegment(segment.name))
      table.Fail("name", "segment name '" + segment.name + "' is used twice");
    const std::string parent = table.OptionalString("parent").value_or("");
    if (parent.empty()) {
      if (!skeleton.segments.empty())
        table.Fail("parent", "only the first segment (the root) may have no parent");
    } else {
      const std::optional<int> index = skeleton.FindSegment(parent);
      if (!index)
        table.Fail("parent", "parent '" + parent + "' is not a segment listed before '" +
                                 segment.name + "' (parents come before their children)");
      segment.parent = *index;
    }
    segment.offset_in_parent = Vector3(table, "offset");
    skeleton.segments.push_back(segment);
  }
  for (const Table& table : TablesOf(root, "marker")) {
    MarkerAttachment marker;
    marker.name = table.String("name");
    if (marker.name.empty()) table.Fail("name", "marker names must not be empty");
    const std::string segment = table.String("segment");
    const std::optional<int> index = skeleton.FindSegment(segment);
    if (!index) table.Fail("segment", "no segment is called '" + segment + "'");
    marker.segment = *index;
    marker.offset_in_segment = Vector3(table, "offset");
    marker.weight = table.OptionalDouble("weight").value_or(1.0);
    if (!(marker.weight >= 0.0)) table.Fail("weight", "must not be negative");
    skeleton.markers.push_back(marker);
  }
  const std::string problem = skeleton.Check();
  if (!problem.empty()) throw InputError(file, "", problem);
  return skeleton;
}

void WriteSkeletonToml(const std::filesystem::path& path, const Skeleton& skeleton) {
  const std::string text = SkeletonTomlText(skeleton);
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

std::string SkeletonTomlText(const Skeleton& skeleton) {
  const std::string problem = skeleton.Check();
  CheckArgument(problem.empty(), "WriteSkeletonToml: " + problem);
  using toml_util::FloatArray;
  using toml_util::Quote;
  std::ostringstream out;
  out << "# Rest pose: every rotation is the identity, segment frames parallel to the world (Z "
         "up).\n";
  out << "# Offsets in metres: a segment's joint origin in its parent's frame (the root's: its "
         "rest\n";
  out << "# position in the world); a marker's position in its segment's frame.\n";
  out << "[skeleton]\n";
  out << "name = " << Quote(skeleton.name) << "\n";
  for (const Segment& segment : skeleton.segments) {
    out << "\n[[segment]]\n";
    out << "name = " << Quote(segment.name) << "\n";
    out << "parent = " << Quote(segment.parent < 0 ? "" : skeleton.segments[segment.parent].name)
        << "\n";
    out << "offset = " << FloatArray(segment.offset_in_parent.data(), 3) << "\n";
  }
  for (const MarkerAttachment& marker : skeleton.markers) {
    out << "\n[[marker]]\n";
    out << "name = " << Quote(marker.name) << "\n";
    out << "segment = " << Quote(skeleton.segments[marker.segment].name) << "\n";
    out << "offset = " << FloatArray(marker.offset_in_segment.data(), 3) << "\n";
    out << "weight = " << toml_util::Float(marker.weight) << "\n";
  }
  return out.str();
}

}  // namespace hamilton
