#include "report/angles_csv.h"

#include <limits>
#include <map>
#include <string>

#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "report/charts.h"

namespace hamilton::report {

namespace {

struct AngleColumns {
  std::string angle;
  std::vector<std::string> components;  // "x", "y", "z"
  std::vector<size_t> columns;          // CSV column of each component
};

std::vector<AngleColumns> GroupColumns(csv::CsvReader& reader) {
  if (!reader.Next()) reader.Fail("no header");
  if (reader.size() < 2 || reader.field(0) != "frame" || reader.field(1) != "time_s")
    reader.Fail("header must start with frame,time_s");
  std::vector<AngleColumns> groups;
  std::map<std::string, size_t> index;
  for (size_t c = 2; c < reader.size(); ++c) {
    const std::string name(reader.field(c));
    const size_t cut = name.rfind('_');
    const std::string angle = cut == std::string::npos ? name : name.substr(0, cut);
    const std::string component = cut == std::string::npos ? name : name.substr(cut + 1);
    auto [it, added] = index.emplace(angle, groups.size());
    if (added) groups.push_back({angle, {}, {}});
    groups[it->second].components.push_back(component);
    groups[it->second].columns.push_back(c);
  }
  return groups;
}

}  // namespace

std::vector<Chart> ReadAnglesCsvCharts(const std::filesystem::path& path, double rate_hz,
                                       int max_points) {
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(path.string(), text);
  const std::vector<AngleColumns> groups = GroupColumns(reader);
  const size_t width = reader.size();
  std::vector<std::vector<float>> columns(width);
  while (reader.Next()) {
    reader.ExpectFields(width);
    for (size_t c = 2; c < width; ++c) {
      double value = std::numeric_limits<double>::quiet_NaN();
      if (!reader.field(c).empty()) value = reader.Double(c, "angle");
      columns[c].push_back(static_cast<float>(value));
    }
  }
  std::vector<Chart> charts;
  for (const AngleColumns& group : groups) {
    std::vector<std::vector<float>> series;
    for (const size_t c : group.columns) series.push_back(columns[c]);
    charts.push_back(MakeChart(group.angle, "deg", rate_hz, max_points, group.components, series));
  }
  return charts;
}

}  // namespace hamilton::report
