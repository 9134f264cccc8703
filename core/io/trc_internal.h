#pragma once
// The pieces of the TRC reader (core/io/trc.cpp) that the whole-file reader and the streaming one
// (core/io/trc_stream.h) share, so that both read a file the same way. Not for other callers.

#include <string>
#include <string_view>
#include <vector>

#include "core/trajectories.h"

namespace hamilton::trc_internal {

struct TrcHeader {
  double rate_hz = 0.0;
  double scale_to_m = 1e-3;         // the file's Units to metres
  std::vector<std::string> labels;  // the names row's marker names
};

// The first five lines of the file (more are ignored; fewer: a truncated header). Throws
// InputError(file, "line N", ...) on a bad header.
TrcHeader ParseHeader(const std::vector<std::string_view>& lines, const std::string& file);

// Whether line `line_index` (0-based, >= 4) holds a data row: not blank, and for line 5 not the
// `X1 Y1 Z1` row.
bool IsDataLine(std::string_view line, size_t line_index);

// Reads the data row at `line_index` (0-based, for errors) into frame `frame` of `out`, whose
// labels are set and frames sized; *frame_number is the row's frame number. Throws InputError.
void ParseRow(std::string_view line, size_t line_index, int frame, double scale_to_m,
              const std::string& file, MarkerTrajectories* out, int* frame_number);

}  // namespace hamilton::trc_internal
