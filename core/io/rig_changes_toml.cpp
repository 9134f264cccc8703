// rig_changes.toml: cameras that moved during a capture (core/io/rig_changes_toml.h).

#include "core/io/rig_changes_toml.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/toml_util.h"
#include "core/rotation/conversions.h"

namespace hamilton {

namespace {

using toml_util::Table;

Eigen::Vector3d Vector3(const Table& table, std::string_view key, const char* what) {
  const std::vector<double> v = table.Doubles(key);
  if (v.size() != 3) table.Fail(key, std::string("expected ") + what);
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

std::string CommentLines(const std::string& text) {
  std::string out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) out += "# " + line + "\n";
  return out;
}

}  // namespace

void WriteRigChangesToml(const std::filesystem::path& path, const std::vector<RigChange>& changes,
                         const std::string& header) {
  std::ostringstream out;
  out << CommentLines(header);
  for (const RigChange& change : changes) {
    CheckArgument(!change.camera.empty(), "WriteRigChangesToml: a change needs a camera name");
    CheckArgument(change.from_frame >= 0, "WriteRigChangesToml: from_frame must not be negative");
    CheckArgument(change.cam_from_world.rotation.coeffs().allFinite() &&
                      change.cam_from_world.translation.allFinite(),
                  "WriteRigChangesToml: camera " + change.camera + " has a non-finite pose");
    const Eigen::Vector3d rotation = QuaternionLog(change.cam_from_world.rotation);
    out << "\n[[change]]\n";
    out << "camera = " << toml_util::Quote(change.camera) << "\n";
    out << "from_frame = " << change.from_frame << "\n";
    out << "rotation = " << toml_util::FloatArray(rotation.data(), 3) << "\n";
    out << "translation = " << toml_util::FloatArray(change.cam_from_world.translation.data(), 3)
        << "\n";
    if (change.lens) out << LensParameterLines(*change.lens);
  }
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

std::vector<RigChange> ReadRigChangesToml(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table document = toml_util::ParseFile(path);
  const Table root(document, file, "");
  std::vector<RigChange> changes;
  for (const Table& table : toml_util::TablesOf(root, "change")) {
    RigChange change;
    change.camera = table.String("camera");
    if (change.camera.empty()) table.Fail("camera", "the camera name must not be empty");
    const int64_t frame = table.Int("from_frame");
    if (frame < 0 || frame > 1000000000) table.Fail("from_frame", "must be between 0 and 1e9");
    change.from_frame = static_cast<int>(frame);
    change.cam_from_world.rotation = QuaternionExp(
        Vector3(table, "rotation", "a Rodrigues vector [rx, ry, rz] (cam_from_world, radians)"));
    change.cam_from_world.translation =
        Vector3(table, "translation", "[tx, ty, tz] (cam_from_world, metres)");
    if (table.Has("matrix") || table.Has("distortions")) change.lens = ReadLensParameters(table);
    changes.push_back(change);
  }
  return changes;
}

}  // namespace hamilton
