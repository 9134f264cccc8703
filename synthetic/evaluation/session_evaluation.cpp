#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/labels_csv.h"
#include "core/io/markers_io.h"
#include "core/io/rig_changes_toml.h"
#include "core/io/trc.h"
#include "core/session.h"
#include "synthetic/evaluation/evaluation.h"

namespace hamilton {

namespace fs = std::filesystem;

namespace {

// truth/visibility.csv: `frame,marker,cameras`, marker by name (or index), cameras = how many
// cameras saw the sample after occlusion. Absent rows count as zero cameras.
std::vector<int> ReadVisibility(const fs::path& path, const MarkerTrajectories& truth) {
  std::vector<int> views(static_cast<size_t>(truth.num_frames) * truth.labels.size(), 0);
  std::map<std::string, int> index;
  for (int m = 0; m < truth.num_markers(); ++m) index[truth.labels[m]] = m;
  std::ifstream in(path);
  CheckInput(static_cast<bool>(in), path.string(), "", "cannot open the file");
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line_number == 1 || line.empty()) continue;
    std::stringstream fields(line);
    std::string frame_text, marker_text, cameras_text;
    std::getline(fields, frame_text, ',');
    std::getline(fields, marker_text, ',');
    std::getline(fields, cameras_text, ',');
    const std::string place = "line " + std::to_string(line_number);
    int frame = -1, cameras = -1, marker = -1;
    try {
      frame = std::stoi(frame_text);
      cameras = std::stoi(cameras_text);
    } catch (const std::exception&) {
      throw InputError(path.string(), place, "expected frame,marker,cameras");
    }
    auto it = index.find(marker_text);
    if (it != index.end()) {
      marker = it->second;
    } else {
      auto [end, error] =
          std::from_chars(marker_text.data(), marker_text.data() + marker_text.size(), marker);
      CheckInput(error == std::errc() && end == marker_text.data() + marker_text.size(),
                 path.string(), place, "unknown marker '" + marker_text + "'");
    }
    CheckInput(frame >= 0 && frame < truth.num_frames && marker >= 0 &&
                   marker < truth.num_markers() && cameras >= 0,
               path.string(), place, "frame, marker or camera count out of range");
    views[truth.Index(frame, marker)] = cameras;
  }
  return views;
}

std::string Number(double value, int decimals = 4) {
  if (!std::isfinite(value)) return "null";
  std::ostringstream out;
  out << std::setprecision(decimals) << std::fixed << value;
  return out.str();
}

std::string Optional(const std::optional<double>& value, int decimals = 4) {
  return value ? Number(*value, decimals) : "null";
}

std::string Stat(const MeanMax& s) {
  return "{\"mean\": " + Number(s.mean) + ", \"max\": " + Number(s.max) + "}";
}

// results/rig_changes.toml against truth/bumps.toml, when both exist (with rig.toml and
// truth/rig.toml, which the turns are measured from).
std::optional<RigChangeEvaluation> EvaluateSessionRigChanges(const SessionPaths& paths) {
  const fs::path found = paths.results() / "rig_changes.toml";
  const fs::path truth = paths.truth() / "bumps.toml";
  if (!fs::exists(found) || !fs::exists(truth) || !fs::exists(paths.rig_toml()) ||
      !fs::exists(paths.truth() / "rig.toml"))
    return std::nullopt;
  const double rate_hz =
      fs::exists(paths.session_toml()) ? ReadSessionToml(paths.session_toml()).rate_hz : 0.0;
  return EvaluateRigChanges(ReadRigChangesToml(found), ReadRigChangesToml(truth),
                            ReadRigToml(paths.rig_toml()), ReadRigToml(paths.truth() / "rig.toml"),
                            rate_hz);
}

// ", \"rig_changes\": {...}" (or null) for the reconstruction object.
std::string RigChangesJson(const std::optional<RigChangeEvaluation>& e) {
  if (!e) return ", \"rig_changes\": null";
  const bool paired = e->matched > 0;
  auto value = [paired](double v, int decimals) { return paired ? Number(v, decimals) : "null"; };
  return ", \"rig_changes\": {\"true\": " + std::to_string(e->true_changes) +
         ", \"found\": " + std::to_string(e->found_changes) +
         ", \"matched\": " + std::to_string(e->matched) +
         ", \"missed\": " + std::to_string(e->missed) +
         ", \"false\": " + std::to_string(e->false_changes) +
         ", \"frame_error_max\": " + (paired ? std::to_string(e->frame_error_max) : "null") +
         ", \"frame_error_max_s\": " + value(e->frame_error_max_s, 4) +
         ", \"rotation_error_deg_max\": " + value(e->rotation_error_deg_max, 5) +
         ", \"turn_error_deg_max\": " + value(e->turn_error_deg_max, 5) +
         ", \"position_error_mm_max\": " + value(e->position_error_mm_max, 4) +
         ", \"focal_error_percent_max\": " + value(e->focal_error_percent_max, 5) +
         ", \"focal_change_error_percent_max\": " + value(e->focal_change_error_percent_max, 5) +
         "}";
}

void RigChangesTable(const std::optional<RigChangeEvaluation>& e,
                     const std::function<void(const std::string&, const std::string&)>& row) {
  if (!e) return;
  row("bumped cameras true/found/false", std::to_string(e->true_changes) + " / " +
                                             std::to_string(e->found_changes) + " / " +
                                             std::to_string(e->false_changes));
  if (e->matched == 0) return;
  row("bump frame error max (frames, s)",
      std::to_string(e->frame_error_max) + ", " + Number(e->frame_error_max_s, 4));
  row("bumped pose error (deg) turn/absolute",
      Number(e->turn_error_deg_max, 5) + " / " + Number(e->rotation_error_deg_max, 5));
  row("bumped camera centre error max (mm)", Number(e->position_error_mm_max, 3));
  row("bumped focal error (%) change/absolute",
      Number(e->focal_change_error_percent_max, 4) + " / " + Number(e->focal_error_percent_max, 4));
}

// The first rows of a reconstruction's table (the whole take's and each subject's).
void ReconstructionRows(const ReconstructionEvaluation& r,
                        const std::function<void(const std::string&, const std::string&)>& row) {
  row("marker RMSE (mm)", Number(r.marker_rmse_mm, 3));
  row("coverage (seen by >= 2 cameras)", Number(100.0 * r.coverage, 2) + " %");
  row("label accuracy", Number(100.0 * r.label_accuracy, 3) + " %");
  row("label swaps", std::to_string(r.swaps));
}

}  // namespace

SessionEvaluation EvaluateSessionDir(const fs::path& dir, const EvaluationOptions& options) {
  const SessionPaths paths(dir);
  const fs::path truth = paths.truth();
  CheckInput(fs::is_directory(truth), truth.string(), "",
             "no truth/ folder: only sessions with reference data can be evaluated");
  SessionEvaluation evaluation;
  if (fs::exists(paths.rig_toml()) && fs::exists(truth / "rig.toml")) {
    // A rig that no bundle adjustment produced ([metadata] adjusted = false, e.g. a rig handed
    // over with the session) is not a calibration result: the calibration figures stay null.
    const Rig rig = ReadRigToml(paths.rig_toml());
    if (rig.adjusted)
      evaluation.calibration = EvaluateCalibration(rig, ReadRigToml(truth / "rig.toml"));
  }

  const fs::path results = paths.results();
  const fs::path markers = paths.markers();
  std::optional<MarkerTrajectories> observed, truth_markers;
  std::vector<int> views;
  if (fs::exists(markers) && fs::exists(truth / "markers.trc")) {
    observed = ReadMarkerTrajectories(markers);
    truth_markers = ReadTrc(truth / "markers.trc");
    if (fs::exists(truth / "visibility.csv"))
      views = ReadVisibility(truth / "visibility.csv", *truth_markers);
    evaluation.reconstruction = EvaluateReconstruction(*observed, *truth_markers, views, options);
    if (std::filesystem::exists(paths.labels_csv())) {
      const std::vector<LabelRecord> labels = ReadLabelsCsv(paths.labels_csv());
      evaluation.reconstruction->swaps_repaired =
          static_cast<int>(std::count_if(labels.begin(), labels.end(), [](const LabelRecord& l) {
            return l.HasFlag(kSwapRepairedFlag);
          }));
    }
  }
  // The skeleton the solve used (a calibrated one, or a copy of the truth), else the truth's.
  const fs::path skeleton_path =
      fs::exists(paths.skeleton_toml()) ? paths.skeleton_toml() : truth / "skeleton.toml";
  if (fs::exists(paths.skeleton_toml()) && fs::exists(truth / "skeleton.toml"))
    evaluation.skeleton = EvaluateSkeleton(ReadSkeletonToml(paths.skeleton_toml()),
                                           ReadSkeletonToml(truth / "skeleton.toml"));
  if (observed && fs::exists(results / "joints.csv") && fs::exists(truth / "joints.csv") &&
      fs::exists(skeleton_path)) {
    evaluation.solve =
        EvaluateSolve(ReadSkeletonToml(skeleton_path), ReadJointsCsv(results / "joints.csv"),
                      ReadJointsCsv(truth / "joints.csv"), *observed);
  }
  evaluation.subjects =
      EvaluateSessionSubjects(dir, observed ? &*observed : nullptr,
                              truth_markers ? &*truth_markers : nullptr, views, options);
  evaluation.rig_changes = EvaluateSessionRigChanges(paths);
  if (observed && fs::exists(truth / "segment_occlusions.csv")) {
    const double rate_hz = observed->rate_hz > 0.0 ? observed->rate_hz : truth_markers->rate_hz;
    evaluation.returning = EvaluateReturning(
        *observed, *truth_markers, views,
        ReadSegmentOcclusionsCsv(truth / "segment_occlusions.csv"),
        std::max(1, static_cast<int>(std::lround(rate_hz))), options.label_gate_m);
  }
  if (fs::exists(results / "timing.toml")) evaluation.timing = ReadTiming(results / "timing.toml");
  return evaluation;
}

std::string EvaluationToJson(const SessionEvaluation& e) {
  std::ostringstream out;
  out << "{\n";
  if (e.calibration) {
    const CalibrationEvaluation& c = *e.calibration;
    out << "  \"calibration\": {\"reprojection_rms_px\": " << Number(c.reprojection_rms_px)
        << ", \"camera_position_error_mm\": " << Stat(c.camera_position_error_mm)
        << ", \"camera_rotation_error_deg\": " << Stat(c.camera_rotation_error_deg)
        << ", \"focal_error_pct\": " << Stat(c.focal_error_pct) << "},\n";
  } else {
    out << "  \"calibration\": {\"reprojection_rms_px\": null, \"camera_position_error_mm\": "
           "{\"mean\": null, \"max\": null}, \"camera_rotation_error_deg\": {\"mean\": null, "
           "\"max\": null}, \"focal_error_pct\": {\"mean\": null, \"max\": null}},\n";
  }
  if (e.reconstruction) {
    const ReconstructionEvaluation& r = *e.reconstruction;
    out << "  \"reconstruction\": {\"marker_rmse_mm\": " << Number(r.marker_rmse_mm)
        << ", \"coverage\": " << Number(r.coverage, 6)
        << ", \"label_accuracy\": " << Number(r.label_accuracy, 6) << ", \"swaps\": " << r.swaps
        << ", \"ghost_share\": " << Number(r.ghost_share, 6) << ", \"swaps_repaired\": "
        << (r.swaps_repaired >= 0 ? std::to_string(r.swaps_repaired) : "null")
        << ", \"matched_by_name\": " << (r.matched_by_name ? "true" : "false")
        << ", \"output_samples\": " << r.output_samples
        << ", \"truth_samples\": " << r.truth_samples << RigChangesJson(e.rig_changes)
        << ReturningJson(e.returning ? &*e.returning : nullptr) << "},\n";
  } else {
    out << "  \"reconstruction\": {\"marker_rmse_mm\": null, \"coverage\": null, "
           "\"label_accuracy\": null, \"swaps\": null, \"ghost_share\": null, "
           "\"swaps_repaired\": null"
        << RigChangesJson(e.rig_changes) << "},\n";
  }
  if (e.solve) {
    const SolveEvaluation& s = *e.solve;
    out << "  \"solve\": {\"joint_angle_rmse_deg\": " << Number(s.joint_angle_rmse_deg)
        << ", \"joint_angle_max_deg\": " << Number(s.joint_angle_max_deg)
        << ", \"marker_residual_rmse_mm\": " << Number(s.marker_residual_rmse_mm);
  } else {
    out << "  \"solve\": {\"joint_angle_rmse_deg\": null, \"joint_angle_max_deg\": null, "
           "\"marker_residual_rmse_mm\": null";
  }
  if (e.skeleton) {
    const SkeletonEvaluation& k = *e.skeleton;
    out << ", \"segment_length_error_mm\": {\"rms\": " << Number(k.segment_length_rms_mm)
        << ", \"max\": " << Number(k.segment_length_max_mm) << ", \"segments\": " << k.segments
        << "}, \"marker_offset_error_mm\": {\"rms\": " << Number(k.marker_offset_rms_mm)
        << ", \"max\": " << Number(k.marker_offset_max_mm) << ", \"markers\": " << k.markers
        << "}, \"hip_centre_error_mm\": {\"left\": " << Number(k.hip_centre_error_mm[0])
        << ", \"right\": " << Number(k.hip_centre_error_mm[1])
        << "}, \"knee_centre_error_mm\": {\"left\": " << Number(k.knee_centre_error_mm[0])
        << ", \"right\": " << Number(k.knee_centre_error_mm[1]) << "}},\n";
  } else {
    out << ", \"segment_length_error_mm\": {\"rms\": null, \"max\": null}, "
           "\"marker_offset_error_mm\": {\"rms\": null, \"max\": null}, "
           "\"hip_centre_error_mm\": {\"left\": null, \"right\": null}, "
           "\"knee_centre_error_mm\": {\"left\": null, \"right\": null}},\n";
  }
  const TimingEvaluation& t = e.timing;
  out << "  \"timing\": {\"calibrate_s\": " << Optional(t.calibrate_s)
      << ", \"reconstruct_s\": " << Optional(t.reconstruct_s)
      << ", \"solve_s\": " << Optional(t.solve_s)
      << ", \"frames\": " << (t.frames > 0 ? std::to_string(t.frames) : "null")
      << ", \"realtime_factor\": " << Optional(t.realtime_factor) << "}"
      << SubjectsToJson(e.subjects) << "\n";
  out << "}\n";
  return out.str();
}

std::string EvaluationToTable(const SessionEvaluation& e) {
  std::ostringstream out;
  auto row = [&out](const std::string& name, const std::string& value) {
    out << "  " << std::left << std::setw(40) << name << value << "\n";
  };
  out << "calibration\n";
  if (e.calibration) {
    const CalibrationEvaluation& c = *e.calibration;
    row("reprojection RMS (px)", Number(c.reprojection_rms_px, 3));
    row("camera position error (mm) mean/max", Number(c.camera_position_error_mm.mean, 3) + " / " +
                                                   Number(c.camera_position_error_mm.max, 3));
    row("camera rotation error (deg) mean/max", Number(c.camera_rotation_error_deg.mean, 4) +
                                                    " / " +
                                                    Number(c.camera_rotation_error_deg.max, 4));
    row("focal length error (%) mean/max",
        Number(c.focal_error_pct.mean, 4) + " / " + Number(c.focal_error_pct.max, 4));
  } else {
    row("(not run)", "");
  }
  out << "reconstruction\n";
  if (e.reconstruction) {
    const ReconstructionEvaluation& r = *e.reconstruction;
    ReconstructionRows(r, row);
    row("ghost share (output samples)", Number(100.0 * r.ghost_share, 3) + " %");
    if (r.swaps_repaired >= 0) row("swaps repaired", std::to_string(r.swaps_repaired));
    if (!r.matched_by_name) row("(tracks matched to truth by position)", "");
    RigChangesTable(e.rig_changes, row);
    if (e.returning) ReturningRows(*e.returning, row);
  } else {
    row("(not run)", "");
  }
  out << "solve\n";
  if (e.solve) {
    const SolveEvaluation& s = *e.solve;
    row("joint angle RMSE (deg)", Number(s.joint_angle_rmse_deg, 3));
    row("joint angle max (deg)", Number(s.joint_angle_max_deg, 3));
    row("marker residual RMSE (mm)", Number(s.marker_residual_rmse_mm, 3));
    std::vector<size_t> order(s.segments.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&s](size_t a, size_t b) {
      return s.per_segment_rmse_deg[a] > s.per_segment_rmse_deg[b];
    });
    std::string worst;
    for (size_t i = 0; i < std::min<size_t>(3, order.size()); ++i)
      worst += (i ? ", " : "") + s.segments[order[i]] + " " +
               Number(s.per_segment_rmse_deg[order[i]], 2);
    if (!worst.empty()) row("worst joints, RMSE (deg)", worst);
    if (!s.unobserved_segments.empty()) {
      std::string names;
      for (const std::string& n : s.unobserved_segments) names += (names.empty() ? "" : ", ") + n;
      row("not evaluated (no markers on or below)", names);
    }
  } else {
    row("(not run)", "");
  }
  if (e.skeleton) {
    const SkeletonEvaluation& k = *e.skeleton;
    row("segment length error (mm) RMS/max", Number(k.segment_length_rms_mm, 3) + " / " +
                                                 Number(k.segment_length_max_mm, 3) + "  (" +
                                                 std::to_string(k.segments) + " segments)");
    row("marker offset error (mm) RMS/max", Number(k.marker_offset_rms_mm, 3) + " / " +
                                                Number(k.marker_offset_max_mm, 3) + "  (" +
                                                std::to_string(k.markers) + " markers)");
    row("hip centre error (mm) L/R",
        Number(k.hip_centre_error_mm[0], 3) + " / " + Number(k.hip_centre_error_mm[1], 3));
    row("knee centre error (mm) L/R",
        Number(k.knee_centre_error_mm[0], 3) + " / " + Number(k.knee_centre_error_mm[1], 3));
  }
  const TimingEvaluation& t = e.timing;
  if (t.frames > 0) {
    out << "timing (" << t.frames << " frames at " << Number(t.rate_hz, 1) << " Hz)\n";
    auto stage = [&](const char* name, const std::optional<double>& seconds) {
      if (!seconds) return row(name, "not run");
      const double fps = *seconds > 0 ? t.frames / *seconds : 0.0;
      row(name,
          Number(*seconds, 3) + " s" +
              (std::string(name) == "calibrate" ? "" : "  (" + Number(fps, 0) + " frames/s)"));
    };
    stage("calibrate", t.calibrate_s);
    stage("reconstruct", t.reconstruct_s);
    stage("solve", t.solve_s);
    if (t.realtime_factor)
      row("real-time factor (reconstruct + solve)", Number(*t.realtime_factor, 2) + " x");
  }
  out << SubjectsToTable(e.subjects);
  return out.str();
}

void WriteTiming(const fs::path& path, const TimingEvaluation& timing) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(17) << "[timing]\n";
    if (timing.calibrate_s) out << "calibrate_s = " << *timing.calibrate_s << "\n";
    if (timing.reconstruct_s) out << "reconstruct_s = " << *timing.reconstruct_s << "\n";
    if (timing.solve_s) out << "solve_s = " << *timing.solve_s << "\n";
    out << "frames = " << timing.frames << "\nrate_hz = " << timing.rate_hz << "\n";
  });
}

TimingEvaluation ReadTiming(const fs::path& path) {
  toml::table table;
  try {
    table = toml::parse_file(path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(path.string(), "line " + std::to_string(e.source().begin.line),
                     std::string(e.description()));
  }
  TimingEvaluation timing;
  const toml::node_view<toml::node> t = table["timing"];
  if (auto v = t["calibrate_s"].value<double>()) timing.calibrate_s = *v;
  if (auto v = t["reconstruct_s"].value<double>()) timing.reconstruct_s = *v;
  if (auto v = t["solve_s"].value<double>()) timing.solve_s = *v;
  timing.frames = t["frames"].value_or(0);
  timing.rate_hz = t["rate_hz"].value_or(0.0);
  const double processing = timing.reconstruct_s.value_or(0.0) + timing.solve_s.value_or(0.0);
  if (timing.frames > 0 && timing.rate_hz > 0 && processing > 0)
    timing.realtime_factor = (timing.frames / timing.rate_hz) / processing;
  return timing;
}

std::string SubjectsToJson(const std::vector<SubjectEvaluation>& subjects) {
  if (subjects.empty()) return "";
  std::ostringstream out;
  out << ",\n  \"subjects\": {";
  for (size_t i = 0; i < subjects.size(); ++i) {
    const SubjectEvaluation& e = subjects[i];
    out << (i ? ", " : "") << "\"" << e.name << "\": {\"reconstruction\": ";
    if (e.reconstruction) {
      const ReconstructionEvaluation& r = *e.reconstruction;
      out << "{\"marker_rmse_mm\": " << Number(r.marker_rmse_mm, 4)
          << ", \"coverage\": " << Number(r.coverage, 6)
          << ", \"label_accuracy\": " << Number(r.label_accuracy, 6) << ", \"swaps\": " << r.swaps
          << ", \"ghost_share\": " << Number(r.ghost_share, 6)
          << ", \"cross_subject_samples\": " << e.cross_subject_samples
          << ", \"output_samples\": " << r.output_samples << "}";
    } else {
      out << "null";
    }
    out << ", \"solve\": ";
    if (e.solve)
      out << "{\"joint_angle_rmse_deg\": " << Number(e.solve->joint_angle_rmse_deg, 4)
          << ", \"joint_angle_max_deg\": " << Number(e.solve->joint_angle_max_deg, 4)
          << ", \"marker_residual_rmse_mm\": " << Number(e.solve->marker_residual_rmse_mm, 4)
          << "}";
    else
      out << "null";
    out << ", \"segment_length_error_mm_rms\": "
        << (e.skeleton ? Number(e.skeleton->segment_length_rms_mm, 4) : "null") << "}";
  }
  out << "}";
  return out.str();
}

std::string SubjectsToTable(const std::vector<SubjectEvaluation>& subjects) {
  std::ostringstream out;
  auto row = [&out](const std::string& name, const std::string& value) {
    out << "  " << std::left << std::setw(40) << name << value << "\n";
  };
  for (const SubjectEvaluation& e : subjects) {
    out << "subject " << e.name << " (labels " << e.prefix << ":...)\n";
    if (e.reconstruction) {
      ReconstructionRows(*e.reconstruction, row);
      row("samples on another subject's markers", std::to_string(e.cross_subject_samples));
    }
    if (e.solve) {
      row("joint angle RMSE (deg)", Number(e.solve->joint_angle_rmse_deg, 3));
      row("marker residual RMSE (mm)", Number(e.solve->marker_residual_rmse_mm, 3));
    }
    if (e.skeleton)
      row("segment length error (mm) RMS", Number(e.skeleton->segment_length_rms_mm, 3));
  }
  return out.str();
}

}  // namespace hamilton
