#pragma once
// TRC marker files (Motion Analysis' format, as OpenSim reads and writes it). See docs/trc_bvh.md.
//
// Reading follows OpenSim's TRCFileAdapter:
//  - line 1 `PathFileType ...`; line 2 the header keys, line 3 their values, split on any run of
//    tabs and spaces. The keys are DataRate CameraRate NumFrames NumMarkers Units OrigDataRate
//    OrigDataStartFrame OrigNumFrames; DataRate and Units are required, the others optional.
//  - line 4 `Frame#  Time  name1  <tab> <tab> name2 ...`: the marker names. The names row is
//    trusted over NumMarkers (real files get NumMarkers wrong); data columns past the named
//    markers are ignored.
//  - line 5 the `X1 Y1 Z1 ...` row (data when it is missing), blank lines, then one row per
//    frame: frame number, time and three cells per marker. Rows with tabs are split on single
//    tabs, so empty cells are kept; a marker with any empty (or NaN) cell is a gap. Short rows
//    leave their last markers as gaps.
//  - Units mm, cm or m (and their spelled-out forms) are honoured: memory is metres.
//  - Rows are samples in file order. TRC frame numbers count from 1, Hamilton's from 0 (as for
//    C3D): `first_frame` is the first row's frame number - 1 (0 when that is below 0). The Time
//    column and NumFrames are not trusted (the rows are).
//  - Axes: positions are kept in the file's own axes (OpenSim files are usually Y up). Turning
//    them to Hamilton's Z-up world is the caller's explicit choice (TrajectoriesYUpToZUp).
//  - Read samples are valid with residual 0 and camera mask 0 (TRC has neither).
//
// Writing: millimetres, tab-separated, the eight header keys (OrigDataStartFrame first_frame + 1),
// `Frame#\tTime` rows with frame number first_frame + f + 1 and time (first_frame + f) / rate_hz,
// empty cells for missing samples (residual < 0 or a non-finite position). Written atomically.

#include <filesystem>
#include <ostream>
#include <string>

#include "core/trajectories.h"

namespace hamilton {

// Throws InputError(file, "line N", what) on bad input.
MarkerTrajectories ReadTrc(const std::filesystem::path& path);

// The same, from the file's contents; `file_name` is used in error messages only.
MarkerTrajectories ParseTrc(const std::string& text, const std::string& file_name = "<trc>");

struct TrcWriteOptions {
  // Decimals of the millimetre values; -1 writes the shortest text that reads back to the same
  // double (exact round trips at the cost of long numbers).
  int decimals = 6;
  // The name written after `PathFileType 4 (X/Y/Z)`; empty: the file name of the target.
  std::string path_file_name;
};

// Throws std::invalid_argument for trajectories that cannot be written (rate_hz <= 0, labels empty
// or with tabs or line breaks, sample arrays of the wrong size), std::runtime_error on I/O failure.
void WriteTrc(const std::filesystem::path& path, const MarkerTrajectories& trajectories,
              const TrcWriteOptions& options = {});

// The text WriteTrc writes.
std::string FormatTrc(const MarkerTrajectories& trajectories, const TrcWriteOptions& options = {});

// Its two parts, for writers that stream (core/io/trc_stream.h): the five header lines of
// `trajectories` (labels, rate, first_frame; its samples are not used) with `num_frames` as the
// NumFrames and OrigNumFrames text, and the data rows of its frames, numbered from first_frame
// (0-based; the rows say first_frame + 1, ...). AppendTrcRows throws std::invalid_argument as
// WriteTrc does.
std::string FormatTrcHeader(const MarkerTrajectories& trajectories, const std::string& num_frames,
                            const TrcWriteOptions& options = {});
void AppendTrcRows(const MarkerTrajectories& trajectories, int first_frame,
                   const TrcWriteOptions& options, std::ostream& out);

}  // namespace hamilton
