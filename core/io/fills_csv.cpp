// fills.csv: `marker,first_frame,last_frame,method`, one row per filled run (core/io/fills_csv.h).

#include "core/io/fills_csv.h"

#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"

namespace hamilton {

namespace {

void CheckPlain(const std::string& text, const char* what) {
  CheckArgument(
      !text.empty() && text.find_first_of(",\"\r\n") == std::string::npos,
      std::string("fills.csv: a ") + what + " must be non-empty without , \" or line breaks");
}

}  // namespace

void WriteFillsCsv(const std::filesystem::path& path, const std::vector<FillRecord>& fills) {
  for (const FillRecord& f : fills) {
    CheckPlain(f.marker, "marker");
    CheckPlain(f.method, "method");
    CheckArgument(f.first_frame >= 0 && f.last_frame >= f.first_frame,
                  "fills.csv: frames must satisfy 0 <= first_frame <= last_frame");
  }
  WriteFileAtomically(path, [&](std::ostream& out) {
    std::string text = "marker,first_frame,last_frame,method\n";
    for (const FillRecord& f : fills) {
      text += f.marker;
      text += ',';
      csv::AppendInt(text, f.first_frame);
      text += ',';
      csv::AppendInt(text, f.last_frame);
      text += ',';
      text += f.method;
      text += '\n';
    }
    out << text;
  });
}

std::vector<FillRecord> ReadFillsCsv(const std::filesystem::path& path) {
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(path.string(), text);
  reader.ReadHeader({"marker", "first_frame", "last_frame", "method"});
  std::vector<FillRecord> fills;
  const long long max = std::numeric_limits<int>::max();
  while (reader.Next()) {
    reader.ExpectFields(4);
    FillRecord f;
    f.marker = std::string(reader.field(0));
    f.first_frame = static_cast<int>(reader.Int(1, "first_frame", 0, max));
    f.last_frame = static_cast<int>(reader.Int(2, "last_frame", f.first_frame, max));
    f.method = std::string(reader.field(3));
    if (f.marker.empty()) reader.Fail("the marker name is empty");
    if (f.method.empty()) reader.Fail("the method is empty");
    fills.push_back(std::move(f));
  }
  return fills;
}

}  // namespace hamilton
