#pragma once
// results/angles.csv (DESIGN.md): one row per frame, `frame,time_s,` then one column per angle
// component in degrees, `<angle>_x`, `_y`, `_z`; empty cells where a frame has no value.

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/io/atomic_file.h"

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
// angles.csv written a chunk of frames at a time (docs/streaming.md): byte for byte what
// WriteAnglesCsv writes of the same frames, through a temporary file beside the target that
// Finish() renames over it (core/io/atomic_file.h). Throws as WriteAnglesCsv does.
class AnglesCsvStreamWriter {
 public:
  // Writes the header.
  AnglesCsvStreamWriter(const std::filesystem::path& path, std::vector<std::string> names,
                        double rate_hz);
  // Appends the next frames (numbered from 0 across every Append): values[frame * names.size() +
  // angle], as AngleTable::values.
  void Append(const std::vector<Eigen::Vector3d>& values);
  // Renames the file over the target; std::runtime_error on a write error.
  void Finish();
  long long frames_written() const { return frames_; }

 private:
  AtomicFileStream file_;
  std::vector<std::string> names_;
  double rate_hz_;
  std::string buffer_;
  long long frames_ = 0;
};

// InputError naming the file and line on a malformed file.
AngleTable ReadAnglesCsv(const std::filesystem::path& path);

}  // namespace hamilton
