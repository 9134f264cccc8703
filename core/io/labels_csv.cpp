// labels.csv: `marker,first_frame,last_frame,confidence,flags` (core/io/labels_csv.h).

#include "core/io/labels_csv.h"

#include <algorithm>
#include <limits>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"

namespace hamilton {

namespace {

void CheckPlain(const std::string& text, const char* what) {
  CheckArgument(
      !text.empty() && text.find_first_of(",;\"\r\n") == std::string::npos,
      std::string("labels.csv: a ") + what + " must be non-empty without , ; \" or line breaks");
}

std::vector<std::string> SplitFlags(std::string_view field) {
  std::vector<std::string> flags;
  size_t start = 0;
  while (start <= field.size()) {
    const size_t end = std::min(field.find(';', start), field.size());
    std::string_view flag = field.substr(start, end - start);
    while (!flag.empty() && flag.front() == ' ') flag.remove_prefix(1);
    while (!flag.empty() && flag.back() == ' ') flag.remove_suffix(1);
    if (!flag.empty()) flags.emplace_back(flag);
    start = end + 1;
  }
  return flags;
}

}  // namespace

bool LabelRecord::HasFlag(const std::string& flag) const {
  return std::find(flags.begin(), flags.end(), flag) != flags.end();
}

void WriteLabelsCsv(const std::filesystem::path& path, const std::vector<LabelRecord>& labels) {
  for (const LabelRecord& l : labels) {
    CheckPlain(l.marker, "marker");
    for (const std::string& flag : l.flags) CheckPlain(flag, "flag");
    CheckArgument(l.first_frame >= 0 && l.last_frame >= l.first_frame,
                  "labels.csv: frames must satisfy 0 <= first_frame <= last_frame");
    CheckArgument(l.confidence >= 0.0 && l.confidence <= 1.0,
                  "labels.csv: the confidence must be in [0, 1]");
  }
  WriteFileAtomically(path, [&](std::ostream& out) {
    std::string text = "marker,first_frame,last_frame,confidence,flags\n";
    for (const LabelRecord& l : labels) {
      text += l.marker;
      text += ',';
      csv::AppendInt(text, l.first_frame);
      text += ',';
      csv::AppendInt(text, l.last_frame);
      text += ',';
      csv::AppendDouble(text, l.confidence);
      text += ',';
      for (size_t i = 0; i < l.flags.size(); ++i) text += (i > 0 ? ";" : "") + l.flags[i];
      text += '\n';
    }
    out << text;
  });
}

std::vector<LabelRecord> ReadLabelsCsv(const std::filesystem::path& path) {
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(path.string(), text);
  reader.ReadHeader({"marker", "first_frame", "last_frame", "confidence", "flags"});
  std::vector<LabelRecord> labels;
  const long long max = std::numeric_limits<int>::max();
  while (reader.Next()) {
    reader.ExpectFields(5);
    LabelRecord l;
    l.marker = std::string(reader.field(0));
    if (l.marker.empty()) reader.Fail("the marker name is empty");
    l.first_frame = static_cast<int>(reader.Int(1, "first_frame", 0, max));
    l.last_frame = static_cast<int>(reader.Int(2, "last_frame", l.first_frame, max));
    l.confidence = reader.Double(3, "confidence");
    if (!(l.confidence >= 0.0 && l.confidence <= 1.0))
      reader.Fail("confidence " + std::string(reader.field(3)) + " is outside [0, 1]");
    l.flags = SplitFlags(reader.field(4));
    labels.push_back(std::move(l));
  }
  return labels;
}

}  // namespace hamilton
