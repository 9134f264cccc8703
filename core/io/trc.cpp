#include "core/io/trc.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/text_lines.h"
#include "core/io/trc_internal.h"

namespace hamilton {

namespace {

constexpr const char* kHeaderKeys[] = {"DataRate",           "CameraRate",   "NumFrames",
                                       "NumMarkers",         "Units",        "OrigDataRate",
                                       "OrigDataStartFrame", "OrigNumFrames"};

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) {
    s.remove_prefix(1);
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

// Splits on single tabs, keeping empty cells, each trimmed of spaces.
std::vector<std::string_view> SplitTabs(std::string_view line) {
  std::vector<std::string_view> out;
  size_t start = 0;
  while (true) {
    const size_t tab = line.find('\t', start);
    out.push_back(Trim(line.substr(start, tab == std::string_view::npos ? tab : tab - start)));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  return out;
}

// Data and names rows: tab-separated when they hold a tab, else whitespace-separated.
std::vector<std::string_view> SplitCells(std::string_view line) {
  return line.find('\t') != std::string_view::npos ? SplitTabs(line) : SplitWords(line);
}

// Parses a whole cell as a double (NaN allowed, returned as NaN); nullopt when it is not a number.
std::optional<double> ParseDouble(std::string_view cell) {
  if (!cell.empty() && cell.front() == '+') cell.remove_prefix(1);
  if (cell.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, error] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
  if (error != std::errc() || end != cell.data() + cell.size()) return std::nullopt;
  return value;
}

std::string LinePlace(size_t index) { return "line " + std::to_string(index + 1); }

double UnitScale(std::string_view units, const std::string& file, size_t line) {
  const std::string u = ToLower(units);
  if (u == "mm" || u == "millimeters" || u == "millimetres") return 1e-3;
  if (u == "cm" || u == "centimeters" || u == "centimetres") return 1e-2;
  if (u == "m" || u == "meters" || u == "metres") return 1.0;
  throw InputError(file, LinePlace(line),
                   "unknown Units '" + std::string(units) + "' (expected mm, cm or m)");
}

// Throws the InputError for data row `line_index`. The row checks below build their messages only
// when they fail (a row holds thousands of cells).
[[noreturn]] void FailRow(const std::string& file, size_t line_index, const std::string& what) {
  throw InputError(file, LinePlace(line_index), what);
}

}  // namespace

namespace trc_internal {

TrcHeader ParseHeader(const std::vector<std::string_view>& lines, const std::string& file) {
  CheckInput(!lines.empty() && Trim(lines[0]).substr(0, 12) == "PathFileType", file, "line 1",
             "not a TRC file: expected 'PathFileType' on the first line");
  CheckInput(lines.size() >= 5, file, LinePlace(lines.size()),
             "truncated header: a TRC file has five header lines before the data");
  const std::vector<std::string_view> keys = SplitWords(lines[1]);
  const std::vector<std::string_view> values = SplitWords(lines[2]);
  CheckInput(values.size() >= keys.size(), file, "line 3",
             "the header has " + std::to_string(keys.size()) + " keys on line 2 but " +
                 std::to_string(values.size()) + " values");
  std::map<std::string, std::string_view> header;
  for (size_t i = 0; i < keys.size(); ++i) header[std::string(keys[i])] = values[i];
  for (const char* key : {"DataRate", "Units"}) {
    CheckInput(header.count(key) > 0, file, "line 2",
               std::string("the header has no ") + key + " key");
  }
  TrcHeader result;
  const std::optional<double> rate = ParseDouble(header["DataRate"]);
  CheckInput(rate && std::isfinite(*rate) && *rate > 0.0, file, "line 3",
             "DataRate '" + std::string(header["DataRate"]) + "' is not a positive number");
  result.rate_hz = *rate;
  result.scale_to_m = UnitScale(header["Units"], file, 2);
  const std::vector<std::string_view> names = SplitCells(lines[3]);
  CheckInput(names.size() >= 2 && ToLower(names[0]) == "frame#" && ToLower(names[1]) == "time",
             file, "line 4", "expected the names row to start with 'Frame#' and 'Time'");
  for (size_t i = 2; i < names.size(); ++i) {
    if (names[i].empty()) continue;
    CheckInput(names[i].find('\r') == std::string_view::npos, file, "line 4",
               "a marker name holds a carriage return");
    result.labels.emplace_back(names[i]);
  }
  return result;
}

bool IsDataLine(std::string_view line, size_t line_index) {
  if (Trim(line).empty()) return false;
  // Line 5 is the X1 Y1 Z1 row (some writers leave it out: then it is data).
  if (line_index == 4) return ParseDouble(SplitWords(line).front()).has_value();
  return true;
}

void ParseRow(std::string_view line, size_t line_index, int frame, double scale_to_m,
              const std::string& file, MarkerTrajectories* out, int* frame_number) {
  const std::vector<std::string_view> cells = SplitCells(line);
  if (cells.empty() || cells[0].empty()) FailRow(file, line_index, "the row has no frame number");
  const std::optional<double> number = ParseDouble(cells[0]);
  if (!(number && std::isfinite(*number) && std::floor(*number) == *number &&
        std::abs(*number) < 1e9)) {
    FailRow(file, line_index, "bad frame number '" + std::string(cells[0]) + "'");
  }
  *frame_number = static_cast<int>(*number);
  if (cells.size() > 1 && !cells[1].empty() && !ParseDouble(cells[1]).has_value())
    FailRow(file, line_index, "bad time '" + std::string(cells[1]) + "'");
  const int markers = out->num_markers();
  for (int m = 0; m < markers; ++m) {
    Eigen::Vector3d p;
    bool present = true;
    for (int axis = 0; axis < 3; ++axis) {
      const size_t column = 2 + 3 * static_cast<size_t>(m) + static_cast<size_t>(axis);
      if (column >= cells.size() || cells[column].empty()) {
        present = false;
        continue;
      }
      const std::optional<double> value = ParseDouble(cells[column]);
      if (!value || std::isinf(*value)) {
        FailRow(file, line_index,
                "bad number '" + std::string(cells[column]) + "' in column " +
                    std::to_string(column + 1) + " (" + "XYZ"[axis] + " of marker '" +
                    out->labels[static_cast<size_t>(m)] + "')");
      }
      if (std::isnan(*value)) present = false;
      p[axis] = *value * scale_to_m;
    }
    if (present) out->Set(frame, m, p, 0.0f);
  }
}

}  // namespace trc_internal

MarkerTrajectories ParseTrc(const std::string& text, const std::string& file_name) {
  using namespace trc_internal;
  const std::vector<std::string_view> lines = SplitLines(text);
  const TrcHeader header = ParseHeader(lines, file_name);

  MarkerTrajectories out;
  out.rate_hz = header.rate_hz;
  out.labels = header.labels;
  // The data are the non-blank lines after the header (IsDataLine).
  std::vector<size_t> rows;
  for (size_t i = 4; i < lines.size(); ++i)
    if (IsDataLine(lines[i], i)) rows.push_back(i);
  CheckInput(rows.size() < static_cast<size_t>(std::numeric_limits<int>::max()), file_name, "",
             "too many rows");
  out.Resize(static_cast<int>(rows.size()));
  for (size_t r = 0; r < rows.size(); ++r) {
    int frame_number = 0;
    ParseRow(lines[rows[r]], rows[r], static_cast<int>(r), header.scale_to_m, file_name, &out,
             &frame_number);
    // TRC frame numbers count from 1, Hamilton's from 0 (as the C3D reader does).
    if (r == 0) out.first_frame = std::max(frame_number - 1, 0);
  }
  return out;
}

MarkerTrajectories ReadTrc(const std::filesystem::path& path) {
  return ParseTrc(ReadFileToString(path), path.string());
}

namespace {

std::string FormatNumber(double value, int decimals) {
  char buffer[64];
  if (decimals < 0) {
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
  }
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) {  // too long for fixed notation: fall back to the shortest form
    const auto shortest = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, shortest.ptr);
  }
  return std::string(buffer, result.ptr);
}

void CheckWritable(const MarkerTrajectories& t) {
  CheckArgument(std::isfinite(t.rate_hz) && t.rate_hz > 0.0, "WriteTrc: rate_hz must be > 0");
  CheckArgument(t.num_frames >= 0, "WriteTrc: num_frames must be >= 0");
  const size_t n = static_cast<size_t>(t.num_frames) * t.labels.size();
  CheckArgument(t.positions.size() == n && t.residuals.size() == n,
                "WriteTrc: positions and residuals must hold num_frames x labels samples");
  for (const std::string& label : t.labels) {
    CheckArgument(!label.empty() && label.find_first_of("\t\r\n") == std::string::npos &&
                      Trim(label) == label,
                  "WriteTrc: marker label '" + label +
                      "' is empty, has a tab or line break, or leading/trailing spaces");
  }
}

}  // namespace

std::string FormatTrcHeader(const MarkerTrajectories& t, const std::string& num_frames,
                            const TrcWriteOptions& options) {
  std::ostringstream out;
  const std::string rate = FormatNumber(t.rate_hz, -1);
  out << "PathFileType\t4\t(X/Y/Z)\t" << options.path_file_name << "\n";
  for (size_t i = 0; i < std::size(kHeaderKeys); ++i) out << (i ? "\t" : "") << kHeaderKeys[i];
  out << "\n"
      << rate << "\t" << rate << "\t" << num_frames << "\t" << t.labels.size() << "\tmm\t" << rate
      << "\t" << (t.first_frame + 1) << "\t" << num_frames << "\n";
  out << "Frame#\tTime";
  for (const std::string& label : t.labels) out << "\t" << label << "\t\t";
  out << "\n\t";
  for (size_t m = 1; m <= t.labels.size(); ++m) out << "\tX" << m << "\tY" << m << "\tZ" << m;
  out << "\n\n";
  return out.str();
}

void AppendTrcRows(const MarkerTrajectories& t, int first_frame, const TrcWriteOptions& options,
                   std::ostream& out) {
  CheckWritable(t);
  const int markers = t.num_markers();
  for (int f = 0; f < t.num_frames; ++f) {
    out << (first_frame + f + 1) << "\t" << FormatNumber((first_frame + f) / t.rate_hz, 6);
    for (int m = 0; m < markers; ++m) {
      const Eigen::Vector3d& p = t.At(f, m);
      if (!t.Valid(f, m) || !p.allFinite()) {
        out << "\t\t\t";
        continue;
      }
      for (int axis = 0; axis < 3; ++axis) {
        out << "\t" << FormatNumber(p[axis] * 1000.0, options.decimals);
      }
    }
    out << "\n";
  }
}

std::string FormatTrc(const MarkerTrajectories& t, const TrcWriteOptions& options) {
  CheckWritable(t);
  std::ostringstream out;
  out << FormatTrcHeader(t, std::to_string(t.num_frames), options);
  AppendTrcRows(t, t.first_frame, options, out);
  return out.str();
}

void WriteTrc(const std::filesystem::path& path, const MarkerTrajectories& trajectories,
              const TrcWriteOptions& options) {
  TrcWriteOptions named = options;
  if (named.path_file_name.empty()) named.path_file_name = path.filename().string();
  const std::string text = FormatTrc(trajectories, named);
  WriteFileAtomically(path, [&](std::ostream& stream) { stream << text; });
}

}  // namespace hamilton
