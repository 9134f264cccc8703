#include "report/file_view.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/c3d.h"
#include "core/io/c3d_point_kinds.h"
#include "core/io/markers_io.h"
#include "core/io/text_lines.h"
#include "report/charts.h"
#include "report/scene.h"

namespace hamilton::report {

namespace fs = std::filesystem;

namespace {

// One chart per angle point: its x, y, z as stored (degrees in Plug-in Gait files).
std::vector<Chart> C3dAngleCharts(const C3dFile& c3d, const std::vector<std::string>& labels,
                                  const std::vector<C3dPointKind>& kinds, int max_points) {
  std::vector<Chart> charts;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int p = 0; p < c3d.num_points; ++p) {
    if (kinds[p] != C3dPointKind::kAngle) continue;
    std::vector<std::vector<float>> xyz(3, std::vector<float>(c3d.num_frames, nan));
    for (int f = 0; f < c3d.num_frames; ++f) {
      const C3dPoint& point = c3d.Point(f, p);
      if (!point.Valid()) continue;
      xyz[0][f] = point.x, xyz[1][f] = point.y, xyz[2][f] = point.z;
    }
    charts.push_back(
        MakeChart(labels[p], "deg", c3d.PointRateHz(), max_points, {"x", "y", "z"}, xyz));
  }
  return charts;
}

Section MarkersSection(const MarkerTrajectories& markers, const FileViewOptions& options,
                       const std::string& what) {
  Section section{"file", "File", {}, {}, {}, {}, {}, {}};
  char text[160];
  std::snprintf(text, sizeof(text), "%s: %d markers, %d frames at %g Hz.", what.c_str(),
                markers.num_markers(), markers.num_frames, markers.rate_hz);
  section.notes.push_back(text);
  if (markers.num_markers() > 0)
    section.grids.push_back(MakeStatusGrid(markers, options.status_bins));
  return section;
}

Report ViewC3d(const fs::path& path, const FileViewOptions& options) {
  const C3dFile c3d = ReadC3d(path);
  const MarkerTrajectories all = C3dToTrajectories(c3d);
  const std::vector<C3dPointKind> kinds = ClassifyC3dPoints(c3d);
  const MarkerTrajectories markers = SelectMarkers(all, C3dMarkerIndices(c3d));
  Report report;
  report.scene = SceneFromTrajectories(markers);
  report.sections.push_back(MarkersSection(markers, options, "C3D"));
  Section angle_section{"angles", "Angles (POINT:ANGLES)", {}, {}, {}, {}, {}, {}};
  angle_section.charts = C3dAngleCharts(c3d, all.labels, kinds, options.chart_points);
  if (angle_section.charts.empty())
    angle_section.notes.push_back("The file lists no POINT:ANGLES.");
  report.sections.push_back(angle_section);
  return report;
}

Report ViewBvh(const fs::path& path) {
  BvhMotion motion = ReadBvh(path);
  BvhYUpToZUp(&motion);
  double low = 0.0, high = 0.0;
  if (motion.num_frames() > 0)
    for (const Eigen::Vector3d& p : BvhJointPositions(motion, 0))
      low = std::min(low, p.z()), high = std::max(high, p.z());
  const bool centimetres = high - low > 3.0;
  if (centimetres) ScaleBvh(&motion, 0.01);
  Report report;
  Scene& scene = report.scene;
  scene.rate_hz = motion.frame_time_s > 0 ? 1.0 / motion.frame_time_s : 0.0;
  scene.num_frames = motion.num_frames();
  for (const BvhJoint& joint : motion.joints) {
    scene.segment_names.push_back(joint.name);
    scene.segment_parents.push_back(joint.parent);
  }
  for (int f = 0; f < motion.num_frames(); ++f)
    for (const Eigen::Vector3d& p : BvhJointPositions(motion, f))
      for (int k = 0; k < 3; ++k) scene.segment_positions.push_back(static_cast<float>(p[k]));
  Section section{"file", "File", {}, {}, {}, {}, {}, {}};
  char text[200];
  std::snprintf(text, sizeof(text),
                "BVH: %zu joints (end sites included), %d frames at %g Hz; drawn Z up, in %s.",
                motion.joints.size(), motion.num_frames(), scene.rate_hz,
                centimetres ? "centimetres (taller than 3 units)" : "metres");
  section.notes.push_back(text);
  report.sections.push_back(section);
  return report;
}

}  // namespace

std::string FileViewOptions::Check() const {
  if (chart_points < 10) return "chart_points must be >= 10";
  if (status_bins < 10) return "status_bins must be >= 10";
  return "";
}

Report CollectFileView(const fs::path& path, const FileViewOptions& options) {
  const std::string problem = options.Check();
  if (!problem.empty()) throw std::invalid_argument("FileViewOptions: " + problem);
  CheckInput(fs::is_regular_file(path), path.string(), "", "no such file");
  const std::string ext = ToLower(path.extension().string());
  Report report;
  if (ext == ".c3d") {
    report = ViewC3d(path, options);
  } else if (ext == ".bvh") {
    report = ViewBvh(path);
  } else if (ext == ".trc") {
    const MarkerTrajectories markers = ReadMarkerTrajectories(path);
    report.scene = SceneFromTrajectories(markers);
    report.sections.push_back(MarkersSection(markers, options, "TRC"));
  } else {
    throw InputError(path.string(), "", "hamilton view reads .c3d, .trc or .bvh files");
  }
  report.title = "Hamilton view: " + path.filename().string();
  report.subtitle = fs::absolute(path).lexically_normal().string();
  return report;
}

}  // namespace hamilton::report
