#include "report/session_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/io/reconstruction_toml.h"
#include "core/io/rig_changes_toml.h"
#include "core/io/text_io.h"
#include "core/io/toml_util.h"
#include "report/angles_csv.h"
#include "report/calibration_figures.h"
#include "report/charts.h"
#include "report/format.h"
#include "report/label_table.h"
#include "report/reconstruction_findings.h"
#include "report/scene.h"
#include "report/take_digest.h"

namespace hamilton::report {

namespace fs = std::filesystem;

namespace {

std::string Join(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

// The results a session holds: the small files read once, the per-frame ones (markers,
// joints.csv) digested a chunk at a time (report/take_digest.h).
struct SessionFiles {
  SessionPaths paths;
  SessionConfig session;
  std::optional<Rig> rig;
  std::optional<Skeleton> skeleton;
  fs::path joints_csv, angles_csv, timing_toml;
  TakeDigest take;
};

TakeDigest DigestSessionTake(const SessionFiles& files, const ReportOptions& options) {
  TakeFiles take;
  if (fs::exists(files.paths.markers())) take.markers = files.paths.markers();
  if (fs::exists(files.joints_csv)) take.joints = files.joints_csv;
  take.skeleton = files.skeleton ? &*files.skeleton : nullptr;
  if (!take.markers.empty() && fs::exists(files.paths.fills_csv()))
    take.fills = ReadFillsCsv(files.paths.fills_csv());
  take.joint_angle_charts = !fs::exists(files.angles_csv);
  take.rate_hz = files.session.rate_hz;
  return DigestTake(take, options.take);
}

SessionFiles ReadSessionFiles(const fs::path& dir, const ReportOptions& options) {
  SessionFiles files{SessionPaths(dir), {}, {}, {}, {}, {}, {}, {}};
  const SessionPaths& paths = files.paths;
  CheckInput(fs::is_regular_file(paths.session_toml()), paths.session_toml().string(), "",
             "not a session folder (no session.toml)");
  files.session = ReadSessionToml(paths.session_toml());
  files.joints_csv = paths.results() / "joints.csv";
  files.angles_csv = paths.results() / "angles.csv";
  files.timing_toml = paths.results() / "timing.toml";
  if (fs::exists(paths.rig_toml())) files.rig = ReadRigToml(paths.rig_toml());
  if (fs::exists(paths.skeleton_toml())) files.skeleton = ReadSkeletonToml(paths.skeleton_toml());
  files.take = DigestSessionTake(files, options);
  return files;
}

// [timing] of results/timing.toml as (key, value) pairs, in key order.
std::vector<std::pair<std::string, double>> ReadTimingKeys(const fs::path& path) {
  std::vector<std::pair<std::string, double>> keys;
  const toml::table document = toml_util::ParseFile(path);
  if (const toml::table* timing = document["timing"].as_table())
    for (const auto& [key, node] : *timing)
      if (const std::optional<double> v = node.value<double>())
        keys.emplace_back(std::string(key.str()), *v);
  return keys;
}

Section SessionSection(const SessionFiles& files) {
  Section section{"session", "Session", {}, {}, {}, {}, {}, {}};
  const SessionConfig& s = files.session;
  section.tables.push_back({"Session",
                            {"name", "rate (Hz)", "frames", "cameras"},
                            {{s.name, Format("%g", s.rate_hz), std::to_string(s.frames),
                              std::to_string(s.cameras.size()) + ": " + Join(s.cameras, ", ")}}});
  Table stages{"Stages", {"stage", "result", "present"}, {}};
  const auto row = [&](const std::string& stage, const fs::path& file) {
    stages.rows.push_back(
        {stage, fs::relative(file, files.paths.root).string(), fs::exists(file) ? "yes" : "no"});
  };
  row("calibrate", files.paths.rig_toml());
  row("reconstruct", files.paths.markers());
  row("solve", files.joints_csv);
  section.tables.push_back(stages);
  if (!fs::exists(files.timing_toml)) {
    section.notes.push_back(
        "No results/timing.toml: the stages' times are written by hamilton run.");
    return section;
  }
  Table timing{"Time per stage (results/timing.toml)", {"key", "value"}, {}};
  for (const auto& [key, value] : ReadTimingKeys(files.timing_toml))
    timing.rows.push_back({key, Format("%.6g", value)});
  section.tables.push_back(timing);
  return section;
}

Section CalibrationSection(const SessionFiles& files) {
  Section section{"calibration", "Calibration", {}, {}, {}, {}, {}, {}};
  if (!files.rig) {
    section.notes.push_back("No rig.toml: the session has not been calibrated.");
    return section;
  }
  const Rig& rig = *files.rig;
  section.notes.push_back(
      "Bundle adjusted: " + std::string(rig.adjusted ? "yes" : "no") +
      "; RMS reprojection error of the rig: " + Format("%.4f px", rig.error_px) +
      " (rig.toml [metadata].error). The cameras are drawn in the 3D view.");
  Table table{"Cameras (rig.toml)",
              {"camera", "size (px)", "fx (px)", "fy (px)", "cx (px)", "cy (px)", "distortion",
               "centre in world (m)"},
              {}};
  for (const Camera& c : rig.cameras) {
    std::vector<std::string> k;
    for (int i = 0; i < c.num_distortion; ++i) k.push_back(Format("%.4g", c.intrinsics[kK1 + i]));
    // Millimetre-small coordinates print as 0.000, not -0.000.
    const Eigen::Vector3d centre =
        c.CenterInWorld().unaryExpr([](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; });
    table.rows.push_back({c.name, std::to_string(c.width) + " x " + std::to_string(c.height),
                          Format("%.2f", c.fx()), Format("%.2f", c.fy()), Format("%.2f", c.cx()),
                          Format("%.2f", c.cy()), k.empty() ? "none" : Join(k, ", "),
                          Format("%.3f", centre.x()) + ", " + Format("%.3f", centre.y()) + ", " +
                              Format("%.3f", centre.z())});
  }
  section.tables.push_back(table);
  AddCalibrationFigures(files.paths.root, &rig, &section);
  return section;
}

// results/reconstruction.toml (reflections, ghosts, swaps) and results/rig_changes.toml.
void AddFindings(const SessionFiles& files, Section* section) {
  const fs::path figures_toml = files.paths.results() / "reconstruction.toml";
  if (fs::exists(figures_toml)) {
    const ReconstructionFigures figures = ReadReconstructionToml(figures_toml);
    section->notes.push_back(FindingsNote(figures));
    section->tables.push_back(FindingsTable(figures));
    section->tables.push_back(CameraFindingsTable(figures));
    // A chart of one bar says no more than the table (takes under 2 s).
    if (figures.ghosts_per_second.size() >= 2) section->charts.push_back(GhostChart(figures));
  } else {
    section->notes.push_back(
        "No results/reconstruction.toml: reflections and ghosts are counted by hamilton "
        "reconstruct.");
  }
  const fs::path changes_toml = files.paths.results() / "rig_changes.toml";
  if (fs::exists(changes_toml) && files.rig) {
    const std::vector<RigChange> changes = ReadRigChangesToml(changes_toml);
    if (!changes.empty())
      section->tables.push_back(RigChangesTable(changes, *files.rig, files.session.rate_hz));
  }
}

Section ReconstructionSection(const SessionFiles& files, const ReportOptions& options) {
  Section section{"reconstruction", "Reconstruction", {}, {}, {}, {}, {}, {}};
  const TakeDigest& take = files.take;
  if (!take.markers) {
    section.notes.push_back("No results/markers.c3d or markers.trc: reconstruction has not run.");
    return section;
  }
  section.notes.push_back(std::to_string(take.labels.size()) + " markers, " +
                          std::to_string(take.marker_frames) + " frames at " +
                          Format("%g", take.marker_rate_hz) + " Hz (" +
                          fs::relative(files.paths.markers(), files.paths.root).string() + ").");
  section.grids.push_back(take.markers->Grid());
  if (fs::exists(files.paths.fills_csv()))
    section.notes.push_back("Filled samples coloured by the method of results/fills.csv.");
  const std::string envelope =
      EnvelopeNote(take.marker_frames, options.take.chart_points, take.marker_rate_hz);
  if (!envelope.empty()) section.notes.push_back(envelope);
  section.charts.push_back(take.markers->ResidualChart());
  section.charts.push_back(take.markers->RaysChart());
  section.tables.push_back(take.markers->MarkersTable());
  if (fs::exists(files.paths.labels_csv())) {
    const std::vector<LabelRecord> labels = ReadLabelsCsv(files.paths.labels_csv());
    section.notes.push_back(LabelNote(labels));
    section.tables.push_back(LabelTable(labels, take.marker_rate_hz));
  }
  AddFindings(files, &section);
  return section;
}

Section SolveSection(const SessionFiles& files, const ReportOptions& options) {
  Section section{"solve", "Solve", {}, {}, {}, {}, {}, {}};
  const TakeDigest& take = files.take;
  if (!fs::exists(files.joints_csv) || !files.skeleton) {
    section.notes.push_back(files.skeleton ? "No results/joints.csv: solve has not run."
                                           : "No skeleton.toml: solve does not run without one.");
    return section;
  }
  const double rate = files.session.rate_hz;
  if (fs::exists(files.angles_csv)) {
    section.notes.push_back("Joint angles from results/angles.csv (the model's angles).");
    section.charts = ReadAnglesCsvCharts(files.angles_csv, rate, options.take.chart_points);
  } else {
    section.notes.push_back(
        "Joint angles: each joint's rotation relative to its parent (results/joints.csv) as "
        "intrinsic XYZ Euler angles, degrees.");
    section.charts = take.joint_angles->Finish();
  }
  const std::string envelope = EnvelopeNote(take.joint_frames, options.take.chart_points, rate);
  if (!envelope.empty()) section.notes.push_back(envelope);
  if (take.solve) take.solve->Finish(&section);
  return section;
}

Section TruthSection(const SessionFiles& files, const ReportOptions& options) {
  Section section{"truth", "Against the truth", {}, {}, {}, {}, {}, {}};
  if (!fs::is_directory(files.paths.truth()))
    section.notes.push_back("No truth/ folder: only synthetic sessions have one.");
  else if (options.evaluation_json.empty())
    section.notes.push_back(options.evaluation_note.empty()
                                ? "The evaluation against truth/ was not given to the report."
                                : options.evaluation_note);
  else
    section.json = options.evaluation_json;
  const double rate = files.session.rate_hz;
  const std::string envelope =
      EnvelopeNote(static_cast<int>(std::max(options.truth_marker_error_mm.size(),
                                             options.truth_joint_angle_error_deg.size())),
                   options.take.chart_points, rate);
  if (!envelope.empty()) section.notes.push_back(envelope);
  if (!options.truth_marker_error_mm.empty())
    section.charts.push_back(MakeChart("Marker error against truth/ per frame (RMS over markers)",
                                       "mm", rate, options.take.chart_points, {"marker error"},
                                       {options.truth_marker_error_mm}));
  if (!options.truth_joint_angle_error_deg.empty())
    section.charts.push_back(MakeChart(
        "Joint-angle error against truth/ per frame (RMS over observed segments)", "deg", rate,
        options.take.chart_points, {"joint-angle error"}, {options.truth_joint_angle_error_deg}));
  return section;
}

}  // namespace

std::string ReportOptions::Check() const {
  if (const std::string problem = take.Check(); !problem.empty()) return problem;
  if (!(frustum_depth_m > 0.0)) return "frustum_depth_m must be > 0";
  return volume.Check();
}

Report CollectSessionReport(const fs::path& dir, const ReportOptions& options) {
  const std::string problem = options.Check();
  if (!problem.empty()) throw std::invalid_argument("ReportOptions: " + problem);
  SessionFiles files = ReadSessionFiles(dir, options);
  Report report;
  report.title = "Hamilton report: " + files.session.name;
  report.subtitle = fs::absolute(dir).lexically_normal().string();
  report.sections = {SessionSection(files), CalibrationSection(files),
                     ReconstructionSection(files, options), SolveSection(files, options),
                     TruthSection(files, options)};
  report.scene = std::move(files.take.scene);
  if (files.skeleton) AddSkeletonModel(*files.skeleton, &report.scene);
  if (files.rig) {
    AddCameras(*files.rig, options.frustum_depth_m, &report.scene);
    const CaptureVolume volume = FindCaptureVolume(*files.rig, options.volume);
    AddCaptureVolume(volume, &report.scene);
    for (Section& section : report.sections)
      if (section.id == "calibration")
        section.notes.push_back(CaptureVolumeNote(volume, options.volume.min_cameras));
  }
  return report;
}

}  // namespace hamilton::report
