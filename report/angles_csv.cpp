#include "report/angles_csv.h"

#include <map>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/io/csv_blocks.h"
#include "report/chart_builder.h"

namespace hamilton::report {

namespace {

struct AngleColumns {
  std::string angle;
  std::vector<std::string> components;  // "x", "y", "z"
  std::vector<size_t> columns;          // CSV column of each component
};

std::vector<AngleColumns> GroupColumns(csv::CsvBlockReader& rows) {
  if (!rows.Next()) throw InputError(rows.file(), "line 1", "no header");
  const csv::CsvReader& reader = rows.row();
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
  // The rows first (a chart's layout needs the frame count), then the values, a block at a time.
  csv::CsvBlockReader counter(path);
  int frames = -1;  // the header is not a frame
  while (counter.Next()) ++frames;
  csv::CsvBlockReader rows(path);
  const std::vector<AngleColumns> groups = GroupColumns(rows);
  const size_t width = rows.row().size();
  std::vector<ChartBuilder> charts;
  std::vector<std::pair<int, int>> chart_of(width, {-1, -1});  // column: chart, series
  for (const AngleColumns& group : groups) {
    for (size_t i = 0; i < group.columns.size(); ++i)
      chart_of[group.columns[i]] = {static_cast<int>(charts.size()), static_cast<int>(i)};
    charts.emplace_back(group.angle, "deg", rate_hz, frames, max_points, group.components);
  }
  for (int frame = 0; rows.Next(); ++frame) {
    const csv::CsvReader& reader = rows.row();
    reader.ExpectFields(width);
    for (size_t c = 2; c < width; ++c) {
      if (reader.field(c).empty()) continue;
      const double value = reader.Double(c, "angle");
      charts[chart_of[c].first].Add(chart_of[c].second, frame, static_cast<float>(value));
    }
  }
  std::vector<Chart> out;
  for (const ChartBuilder& chart : charts) out.push_back(chart.Finish());
  return out;
}

}  // namespace hamilton::report
