#include "core/io/angles_csv.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/io/csv.h"

namespace hamilton {

namespace {

std::string AnglesCsvHeader(const std::vector<std::string>& names) {
  std::string buffer = "frame,time_s";
  for (const std::string& name : names)
    for (const char* c : {"_x", "_y", "_z"}) buffer += "," + name + c;
  buffer += '\n';
  return buffer;
}

// Frame f's row: its number, its time and the angles values[0, n).
void AppendAnglesCsvRow(long long f, double rate_hz, const Eigen::Vector3d* values, size_t n,
                        std::string& buffer) {
  csv::AppendInt(buffer, f);
  buffer += ',';
  csv::AppendDouble(buffer, f / rate_hz);
  for (size_t a = 0; a < n; ++a)
    for (int c = 0; c < 3; ++c) {
      buffer += ',';
      const double v = values[a][c];
      if (std::isfinite(v)) csv::AppendDouble(buffer, v);
    }
  buffer += '\n';
}

void CheckTable(double rate_hz, size_t names, size_t values) {
  if (rate_hz <= 0.0) throw std::invalid_argument("WriteAnglesCsv: rate_hz must be > 0");
  if (names > 0 && values % names != 0)
    throw std::invalid_argument("WriteAnglesCsv: values do not fill whole frames");
}

}  // namespace

void WriteAnglesCsv(const std::filesystem::path& path, const AngleTable& table) {
  CheckTable(table.rate_hz, table.names.size(), table.values.size());
  std::string buffer = AnglesCsvHeader(table.names);
  const size_t n = table.names.size();
  for (int f = 0; f < table.num_frames(); ++f)
    AppendAnglesCsvRow(f, table.rate_hz, table.values.data() + f * n, n, buffer);
  WriteFileAtomically(path, [&](std::ostream& out) { out << buffer; });
}

AnglesCsvStreamWriter::AnglesCsvStreamWriter(const std::filesystem::path& path,
                                             std::vector<std::string> names, double rate_hz)
    : file_(path), names_(std::move(names)), rate_hz_(rate_hz) {
  CheckTable(rate_hz_, names_.size(), 0);
  file_.stream() << AnglesCsvHeader(names_);
}

void AnglesCsvStreamWriter::Append(const std::vector<Eigen::Vector3d>& values) {
  CheckTable(rate_hz_, names_.size(), values.size());
  buffer_.clear();
  const size_t n = names_.size();
  const size_t frames = n == 0 ? 0 : values.size() / n;
  for (size_t f = 0; f < frames; ++f)
    AppendAnglesCsvRow(frames_++, rate_hz_, values.data() + f * n, n, buffer_);
  file_.stream() << buffer_;
}

void AnglesCsvStreamWriter::Finish() { file_.Commit(); }

AngleTable ReadAnglesCsv(const std::filesystem::path& path) {
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(path.string(), text);
  if (!reader.Next()) reader.Fail("empty file: want the header frame,time_s,...");
  if (reader.size() < 2 || reader.field(0) != "frame" || reader.field(1) != "time_s" ||
      (reader.size() - 2) % 3 != 0)
    reader.Fail("want the header frame,time_s,<angle>_x,<angle>_y,<angle>_z,...");
  AngleTable table;
  for (size_t i = 2; i < reader.size(); i += 3) {
    const std::string x(reader.field(i));
    if (x.size() < 3 || x.substr(x.size() - 2) != "_x") reader.Fail("column " + x + ": want _x");
    table.names.push_back(x.substr(0, x.size() - 2));
  }
  const size_t columns = reader.size();
  double last_time = 0.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int f = 0; reader.Next(); ++f) {
    reader.ExpectFields(columns);
    if (reader.Int(0, "frame", f, f) != f) reader.Fail("frames must count from 0");
    last_time = reader.Double(1, "time_s");
    if (f == 1 && last_time > 0.0) table.rate_hz = 1.0 / last_time;
    for (size_t a = 0; a < table.names.size(); ++a) {
      Eigen::Vector3d v(nan, nan, nan);
      for (int c = 0; c < 3; ++c) {
        const size_t i = 2 + 3 * a + c;
        if (!reader.field(i).empty()) v[c] = reader.Double(i, table.names[a]);
      }
      table.values.push_back(v);
    }
  }
  return table;
}

}  // namespace hamilton
