#include "report/report_html.h"

#include <algorithm>
#include <cctype>
#include <ostream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "report/json_writer.h"
#include "report/track_codec.h"

namespace hamilton::report {

namespace {

void WriteFloats(JsonWriter& json, std::string_view key, const std::vector<float>& values) {
  json.Key(key).String(Base64Floats(values));
}

void WriteTable(JsonWriter& json, const Table& table) {
  json.BeginObject().Field("title", table.title).Strings("columns", table.columns);
  json.Key("rows").BeginArray();
  for (const std::vector<std::string>& row : table.rows) {
    json.BeginArray();
    for (const std::string& cell : row) json.String(cell);
    json.EndArray();
  }
  json.EndArray().EndObject();
}

void WriteGrid(JsonWriter& json, const StatusGrid& grid) {
  json.BeginObject().Strings("markers", grid.markers).Field("bins", grid.bins);
  json.Field("frames_per_bin", grid.frames_per_bin).Field("rate_hz", grid.rate_hz);
  json.Key("codes").String(Base64(grid.codes)).Strings("fill_methods", grid.fill_methods);
  json.EndObject();
}

void WriteChart(JsonWriter& json, const Chart& chart) {
  json.BeginObject().Field("title", chart.title).Field("unit", chart.unit);
  json.Field("x_unit", chart.x_unit).Key("bars").Bool(chart.bars);
  WriteFloats(json, "time_s", chart.time_s);
  json.Strings("names", chart.names).Key("series").BeginArray();
  for (const std::vector<float>& s : chart.series) json.String(Base64Floats(s));
  json.EndArray().EndObject();
}

void WriteSection(JsonWriter& json, const Section& section) {
  json.BeginObject().Field("id", section.id).Field("title", section.title);
  json.Strings("notes", section.notes);
  json.Key("tables").BeginArray();
  for (const Table& table : section.tables) WriteTable(json, table);
  json.EndArray().Key("grids").BeginArray();
  for (const StatusGrid& grid : section.grids) WriteGrid(json, grid);
  json.EndArray().Key("charts").BeginArray();
  for (const Chart& chart : section.charts) WriteChart(json, chart);
  json.EndArray().Key("images").BeginArray();
  for (const Image& image : section.images)
    json.BeginObject().Field("title", image.title).Field("png", image.png_base64).EndObject();
  json.EndArray().Key("json");
  if (section.json.empty())
    json.Null();
  else
    json.Raw(section.json);
  json.EndObject();
}

void WritePoint(JsonWriter& json, const std::array<float, 3>& p) {
  json.BeginArray().Number(p[0]).Number(p[1]).Number(p[2]).EndArray();
}

// Frames per chunk of the tracks: the page decodes the first chunk before it shows the 3D view and
// the others in the background, or at once when the view is scrubbed to one of them.
constexpr int kChunkFrames = 2400;

// Point tracks as report/track_codec.h encodes them, in chunks of kChunkFrames frames (contiguous
// slices: the arrays are frame-major), each with its checksum.
void WriteTracks(JsonWriter& json, std::string_view key, const std::vector<float>& positions,
                 const std::vector<float>& residuals_mm, int points) {
  const int frames = points > 0 ? static_cast<int>(positions.size() / (3 * points)) : 0;
  json.Key(key).BeginObject().Field("frames", frames).Field("points", points);
  json.Field("chunk_frames", kChunkFrames).Key("chunks").BeginArray();
  for (int begin = 0; begin < frames; begin += kChunkFrames) {
    const int count = std::min(kChunkFrames, frames - begin);
    const size_t first = static_cast<size_t>(begin) * points;
    const std::span<const float> slice(positions.data() + 3 * first,
                                       3 * count * static_cast<size_t>(points));
    const std::span<const float> residuals =
        residuals_mm.empty() ? std::span<const float>()
                             : std::span<const float>(residuals_mm.data() + first,
                                                      count * static_cast<size_t>(points));
    int64_t checksum = 0;
    const std::vector<uint8_t> encoded =
        EncodeTracks(slice, residuals, count, points, {}, &checksum);
    json.BeginObject().Field("frames", count).Key("checksum").Int(checksum);
    json.Key("data").String(Base64(encoded)).EndObject();
  }
  json.EndArray().EndObject();
}

void WriteScene(JsonWriter& json, const Scene& scene) {
  const TrackCodecOptions codec;
  // A decimated scene (report/scene.h, SceneFrameStep) plays at its own rate; the page says which
  // frames of the take it shows. A scene of every frame has the fields it always had.
  const int step = std::max(1, scene.frame_step);
  json.BeginObject().Field("rate_hz", scene.rate_hz / step).Field("num_frames", scene.num_frames);
  if (step > 1)
    json.Field("frame_step", step)
        .Field("take_frames", scene.take_frames)
        .Field("take_rate_hz", scene.rate_hz);
  json.Field("track_step_m", codec.step_m).Field("residual_step_mm", codec.residual_step_mm);
  json.Strings("marker_labels", scene.marker_labels).Ints("marker_segments", scene.marker_segments);
  json.Strings("segment_names", scene.segment_names).Ints("segment_parents", scene.segment_parents);
  json.Key("cameras").BeginArray();
  for (const CameraGlyph& camera : scene.cameras) {
    json.BeginObject().Field("name", camera.name).Key("center");
    WritePoint(json, camera.center);
    json.Key("corners").BeginArray();
    for (const std::array<float, 3>& corner : camera.corners) WritePoint(json, corner);
    json.EndArray().EndObject();
  }
  json.EndArray().Key("volume_box").BeginArray();
  for (float v : scene.volume_box) json.Number(v);
  json.EndArray().EndObject();
}

std::string ReadWebFile(const std::filesystem::path& path, const std::string& closing_tag) {
  CheckInput(std::filesystem::is_regular_file(path), path.string(), "",
             "the report's JavaScript bundle is missing: build the hamilton target (it runs npm ci "
             "and esbuild in report/web), or set HAMILTON_REPORT_WEB to a folder holding "
             "report.js and report.css");
  std::string text = ReadFileToString(path);
  std::string lower = text;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  CheckInput(lower.find(closing_tag) == std::string::npos, path.string(), "",
             "holds '" + closing_tag + "' and cannot be inlined in HTML");
  return text;
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out.push_back(c);
  }
  return out;
}

}  // namespace

std::string TracksToJson(const Scene& scene) {
  JsonWriter json;
  json.BeginObject();
  WriteTracks(json, "markers", scene.marker_positions, scene.marker_residuals_mm,
              static_cast<int>(scene.marker_labels.size()));
  WriteTracks(json, "segments", scene.segment_positions, {},
              static_cast<int>(scene.segment_names.size()));
  json.EndObject();
  return json.text();
}

std::string ReportToJson(const Report& report) {
  JsonWriter json;
  json.BeginObject().Field("title", report.title).Field("subtitle", report.subtitle);
  json.Key("sections").BeginArray();
  for (const Section& section : report.sections) WriteSection(json, section);
  json.EndArray().Key("scene");
  WriteScene(json, report.scene);
  json.EndObject();
  return json.text();
}

void WriteReportHtml(const std::filesystem::path& path, const Report& report,
                     const std::filesystem::path& web_dir) {
  const std::string script = ReadWebFile(web_dir / "report.js", "</script");
  const std::string style = ReadWebFile(web_dir / "report.css", "</style");
  const std::string data = ReportToJson(report);
  const std::string tracks = TracksToJson(report.scene);
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        << "<title>" << HtmlEscape(report.title) << "</title>\n<style>\n"
        << style << "\n</style>\n</head>\n<body>\n<div id=\"app\"></div>\n"
        << "<script type=\"application/json\" id=\"hamilton-data\">" << data << "</script>\n"
        << "<script>\n"
        << script << "\n</script>\n"
        << "<script type=\"application/json\" id=\"hamilton-tracks\">" << tracks << "</script>\n"
        << "</body>\n</html>\n";
  });
}

}  // namespace hamilton::report
