#include "report/file_view.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <limits>
#include <set>

#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "report/charts.h"
#include "report/scene.h"

namespace hamilton::report {

namespace fs = std::filesystem;

namespace {

std::string Extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// The columns `keep` of `all`, in that order.
MarkerTrajectories KeepMarkers(const MarkerTrajectories& all, const std::vector<int>& keep) {
  MarkerTrajectories out;
  out.rate_hz = all.rate_hz;
  out.first_frame = all.first_frame;
  for (const int m : keep) out.labels.push_back(all.labels[m]);
  out.Resize(all.num_frames);
  for (int f = 0; f < all.num_frames; ++f)
    for (size_t k = 0; k < keep.size(); ++k) {
      const size_t from = all.Index(f, keep[k]);
      out.Set(f, static_cast<int>(k), all.positions[from], all.residuals[from],
              all.camera_masks[from]);
    }
  return out;
}

// Labels of the C3D's POINT:ANGLES, FORCES, MOMENTS, POWERS and SCALARS: points that are not
// markers.
std::set<std::string> NonMarkerLabels(const C3dFile& c3d, std::set<std::string>* angles) {
  std::set<std::string> labels;
  for (const char* type : {"ANGLES", "FORCES", "MOMENTS", "POWERS", "SCALARS"}) {
    if (const C3dParameter* p = c3d.Find("POINT", type))
      for (const std::string& label : p->Strings()) {
        if (label.empty()) continue;
        labels.insert(label);
        if (std::string(type) == "ANGLES") angles->insert(label);
      }
  }
  return labels;
}

// One chart per angle point: its x, y, z as stored (degrees in Plug-in Gait files).
std::vector<Chart> C3dAngleCharts(const C3dFile& c3d, const std::vector<std::string>& labels,
                                  const std::set<std::string>& angles, int max_points) {
  std::vector<Chart> charts;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int p = 0; p < c3d.num_points; ++p) {
    if (!angles.count(labels[p])) continue;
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
  std::set<std::string> angles;
  const std::set<std::string> skip = NonMarkerLabels(c3d, &angles);
  std::vector<int> keep;
  for (int m = 0; m < all.num_markers(); ++m)
    if (!skip.count(all.labels[m])) keep.push_back(m);
  const MarkerTrajectories markers = KeepMarkers(all, keep);
  Report report;
  report.scene = SceneFromTrajectories(markers);
  report.sections.push_back(MarkersSection(markers, options, "C3D"));
  Section angle_section{"angles", "Angles (POINT:ANGLES)", {}, {}, {}, {}, {}, {}};
  angle_section.charts = C3dAngleCharts(c3d, all.labels, angles, options.chart_points);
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
  const std::string ext = Extension(path);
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
