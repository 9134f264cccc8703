#pragma once
// What an HTML report shows, as plain data: sections of tables, charts and notes, and one 3D scene
// at full frame rate. report/session_report.h and report/file_view.h collect it from files;
// report/report_html.h writes it into a page. Units: metres and seconds in the scene, the unit
// named by each chart or table otherwise.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace hamilton::report {

// A chart of series over time, already decimated for an overview (NaN where a series has no
// value). All series share `time_s`.
struct Chart {
  std::string title;
  std::string unit;  // of the values, e.g. "deg", "mm"
  std::vector<float> time_s;
  std::vector<std::string> names;          // one per series
  std::vector<std::vector<float>> series;  // each time_s.size() long
  // The x axis: time in seconds unless the chart says otherwise (e.g. a histogram's "mm").
  std::string x_unit = "s";
  bool bars = false;  // drawn as bars (a histogram: time_s holds the bins' centres)
};

// A picture shown in a section, e.g. a camera's coverage picture: a PNG, base64.
struct Image {
  std::string title;
  std::string png_base64;
};

struct Table {
  std::string title;
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;  // each columns.size() long
};

// Which samples of each marker are measured, filled or missing, binned over time for a marker x
// time picture: codes[marker * bins + bin] is one of the StatusCode values.
enum StatusCode : uint8_t {
  kStatusMeasured = 0,  // every sample of the bin measured
  kStatusFilled = 1,    // some filled (residual 0), none missing
  kStatusPartGap = 2,   // some missing
  kStatusGap = 3,       // all missing
  // kStatusFilledBy + k: some filled by StatusGrid::fill_methods[k] (results/fills.csv), none
  // missing (a bin filled by several methods takes the one with the most samples).
  kStatusFilledBy = 4,
};
struct StatusGrid {
  std::vector<std::string> markers;
  int bins = 0;
  int frames_per_bin = 1;
  double rate_hz = 0.0;
  std::vector<uint8_t> codes;
  std::vector<std::string> fill_methods;  // empty when the take has no results/fills.csv
};

struct Section {
  std::string id;                  // HTML anchor
  std::string title;               // heading
  std::vector<std::string> notes;  // sentences shown first (e.g. why a section is empty)
  std::vector<Table> tables;
  std::vector<StatusGrid> grids;
  std::vector<Chart> charts;
  std::vector<Image> images;
  std::string json;  // a JSON object shown as a table of its keys (empty: none)
};

// A camera as the viewer draws it: its centre and the four corners of its image plane at a fixed
// depth in front of it (top-left, top-right, bottom-right, bottom-left), world frame, metres.
struct CameraGlyph {
  std::string name;
  std::array<float, 3> center{};
  std::array<std::array<float, 3>, 4> corners{};
};

// The 3D viewer's content: every frame_step-th frame of the take (every frame when 1; see
// SceneFrameStep in report/scene.h). Scene frame f is take frame f * frame_step; sample (scene
// frame f, marker m) sits at (f * markers + m) * 3 in marker_positions and f * markers + m in
// marker_residuals_mm.
struct Scene {
  double rate_hz = 0.0;  // of the take
  int num_frames = 0;    // scene frames
  int frame_step = 1;
  int take_frames = 0;  // frames of the take when frame_step > 1
  std::vector<std::string> marker_labels;
  std::vector<int> marker_segments;        // per marker: index into segment_names, -1 none
  std::vector<float> marker_positions;     // metres, NaN when missing
  std::vector<float> marker_residuals_mm;  // -1 missing, 0 filled, > 0 reconstruction residual
  std::vector<std::string> segment_names;  // skeleton segments (or BVH joints)
  std::vector<int> segment_parents;        // -1 for a root
  std::vector<float> segment_positions;    // [frame][segment][xyz], origins, metres; may be empty
  std::vector<CameraGlyph> cameras;
  // The capture volume (report/capture_volume.h): min x, y, z then max x, y, z, metres; empty
  // when there is none.
  std::vector<float> volume_box;
};

struct Report {
  std::string title;     // page title, e.g. the session's name
  std::string subtitle;  // e.g. the folder or file shown
  std::vector<Section> sections;
  Scene scene;
};

}  // namespace hamilton::report
