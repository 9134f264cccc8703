// rig.toml: the anipose / Pose2Sim calibration layout (docs/formats.md).

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <tuple>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/intrinsics_toml.h"
#include "core/io/text_io.h"
#include "core/io/toml_util.h"
#include "core/rotation/conversions.h"

namespace hamilton {

namespace {

using toml_util::Table;

Camera ReadCamera(const Table& table, const std::string& key) {
  Camera camera;
  camera.name = table.OptionalString("name").value_or(key);
  if (camera.name.empty()) table.Fail("name", "the camera name must not be empty");

  const std::vector<int64_t> size = table.Ints("size");
  if (size.size() != 2) table.Fail("size", "expected [width, height]");
  if (size[0] <= 0 || size[1] <= 0 || size[0] > 1000000 || size[1] > 1000000)
    table.Fail("size", "width and height must be positive");
  camera.width = static_cast<int>(size[0]);
  camera.height = static_cast<int>(size[1]);

  const LensParameters lens = ReadLensParameters(table);

  const std::vector<double> rotation = table.Doubles("rotation");
  if (rotation.size() != 3)
    table.Fail("rotation", "expected a Rodrigues vector [rx, ry, rz] (cam_from_world, radians)");
  const std::vector<double> translation = table.Doubles("translation");
  if (translation.size() != 3)
    table.Fail("translation", "expected [tx, ty, tz] (cam_from_world, metres)");

  if (table.OptionalBool("fisheye").value_or(false))
    table.Fail(
        "fisheye",
        "fisheye cameras are not supported (only OpenCV's pinhole model with k1..k6, p1, p2)");

  const Rigid3d cam_from_world(
      QuaternionExp(Eigen::Vector3d(rotation[0], rotation[1], rotation[2])),
      Eigen::Vector3d(translation[0], translation[1], translation[2]));
  camera.cam_from_world = cam_from_world;
  return WithLens(camera, lens);
}

}  // namespace

Rig ReadRigToml(const std::filesystem::path& path) {
  const std::string file = path.string();
  const toml::table document = toml_util::ParseFile(path);
  Rig rig;
  // toml++ keeps tables in key order; the file's order is the order of the tables' first lines.
  std::vector<std::tuple<int, std::string, const toml::table*>> camera_tables;
  for (const auto& [key, node] : document) {
    const std::string name(key.str());
    if (name == "metadata") {
      if (!node.is_table()) throw InputError(file, "metadata", "expected a table [metadata]");
      const Table metadata(*node.as_table(), file, "[metadata]");
      rig.adjusted = metadata.OptionalBool("adjusted").value_or(false);
      rig.error_px = metadata.OptionalDouble("error").value_or(0.0);
      continue;
    }
    if (!node.is_table())
      throw InputError(file, name,
                       "expected a camera table [" + name + "] (only tables at the top level)");
    camera_tables.emplace_back(toml_util::LineOf(node), name, node.as_table());
  }
  std::stable_sort(camera_tables.begin(), camera_tables.end(),
                   [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
  if (camera_tables.empty()) throw InputError(file, "", "no camera tables: the rig has no cameras");
  std::set<std::string> names;
  for (const auto& [line, key, table] : camera_tables) {
    const Table camera_table(*table, file, "[" + key + "]");
    rig.cameras.push_back(ReadCamera(camera_table, key));
    if (!names.insert(rig.cameras.back().name).second)
      camera_table.Fail("name", "camera name '" + rig.cameras.back().name + "' is used twice");
  }
  return rig;
}

Rig ReadRigToml(const std::filesystem::path& path, const std::vector<std::string>& camera_order) {
  Rig file_rig = ReadRigToml(path);
  Rig rig = file_rig;
  rig.cameras.clear();
  for (const std::string& name : camera_order) {
    const std::optional<int> index = file_rig.Find(name);
    if (!index)
      throw InputError(path.string(), "", "no camera '" + name + "' (the session lists it)");
    rig.cameras.push_back(file_rig.cameras[*index]);
  }
  return rig;
}

void WriteRigToml(const std::filesystem::path& path, const Rig& rig) {
  using toml_util::Float;
  using toml_util::FloatArray;
  std::ostringstream out;
  for (const Camera& camera : rig.cameras) {
    CheckArgument(!camera.fisheye, "WriteRigToml: camera " + camera.name + " is fisheye");
    CheckArgument(!camera.name.empty() && camera.width > 0 && camera.height > 0,
                  "WriteRigToml: camera '" + camera.name + "' needs a name and a positive size");
    bool finite = camera.cam_from_world.rotation.coeffs().allFinite() &&
                  camera.cam_from_world.translation.allFinite();
    for (double value : camera.intrinsics) finite = finite && std::isfinite(value);
    CheckArgument(finite, "WriteRigToml: camera " + camera.name + " has non-finite parameters");
    out << "[" << toml_util::Key(camera.name) << "]\n";
    out << "name = " << toml_util::Quote(camera.name) << "\n";
    out << "size = [" << camera.width << ", " << camera.height << "]\n";
    out << LensParameterLines(LensOf(camera));
    const Eigen::Vector3d rotation = QuaternionLog(camera.cam_from_world.rotation);
    out << "rotation = " << FloatArray(rotation.data(), 3) << "\n";
    out << "translation = " << FloatArray(camera.cam_from_world.translation.data(), 3) << "\n";
    out << "fisheye = false\n\n";
  }
  out << "[metadata]\n";
  out << "adjusted = " << (rig.adjusted ? "true" : "false") << "\n";
  out << "error = " << Float(rig.error_px) << "\n";
  const std::string text = out.str();
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

}  // namespace hamilton
