#pragma once
// results/angles.csv (DESIGN.md): one row per frame, `frame,time_s,` then one column per angle
// component in degrees, `<angle>_x`, `_y`, `_z`; empty cells where a frame has no value.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hamilton {

struct AngleTable {
  double rate_hz = 0.0;
  std::vector<std::string> names;       // "LHipAngles", ...
  std::vector<Eigen::Vector3d> values;  // [frame * names.size() + angle], degrees; NaN: empty
  int num_frames() const {
    return names.empty() ? 0 : static_cast<int>(values.size() / names.size());
  }
};

void WriteAnglesCsv(const std::filesystem::path& path, const AngleTable& table);
// InputError naming the file and line on a malformed file.
AngleTable ReadAnglesCsv(const std::filesystem::path& path);

}  // namespace hamilton
