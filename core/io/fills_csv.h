#pragma once
// fills.csv (DESIGN.md): one row per filled run of a marker,
// `marker,first_frame,last_frame,method`, frames inclusive and counted from 0 as everywhere in
// Hamilton (a C3D's frame number - 1), method `spline`, `quintic`, `pattern`, `rigid`, ... . The
// filled samples themselves carry residual 0 in a C3D. Written atomically.

#include <filesystem>
#include <string>
#include <vector>

namespace hamilton {

struct FillRecord {
  std::string marker;
  int first_frame = 0;  // first filled frame
  int last_frame = 0;   // last filled frame (inclusive)
  std::string method;
};

// Throws std::invalid_argument for a marker or method holding a comma, quote or line break (CSV
// without quoting), std::runtime_error on I/O failure.
void WriteFillsCsv(const std::filesystem::path& path, const std::vector<FillRecord>& fills);

// Throws InputError naming the file and line for a malformed file.
std::vector<FillRecord> ReadFillsCsv(const std::filesystem::path& path);

}  // namespace hamilton
