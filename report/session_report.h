#pragma once
// `hamilton report DIR`: the report of a session folder, collected from its result files only
// (rig.toml, skeleton.toml, results/markers.c3d or .trc, results/joints.csv, results/angles.csv,
// results/timing.toml). A section whose inputs do not exist says so instead of failing. The
// per-frame files are read a chunk of frames at a time (report/take_digest.h): memory does not
// grow with the take.

#include <filesystem>
#include <string>
#include <vector>

#include "report/capture_volume.h"
#include "report/report_data.h"
#include "report/take_digest.h"

namespace hamilton::report {

struct ReportOptions {
  // How the take's results are read and drawn: points per chart series (every frame up to
  // chart_points), the marker x time picture's bins, and the 3D view's frames at most (a longer
  // take is shown at every k-th frame, k = ceil(frames / scene_max_frames), and the page says so).
  TakeDigestOptions take;
  double frustum_depth_m = 0.25;  // how far in front of a camera its image plane is drawn
  CaptureVolumeOptions volume;    // the capture volume stated and drawn (report/capture_volume.h)
  // `hamilton evaluate DIR --json` of the session (its figures against DIR/truth), made by the
  // caller, which may use the evaluation library; empty when there is none.
  std::string evaluation_json;
  // Shown in place of the figures when evaluation_json is empty (e.g. why the evaluation failed).
  std::string evaluation_note;
  // The evaluation's errors frame by frame (NaN where a frame has none; empty when not
  // evaluated), charted over time in "Against the truth": the marker error against truth/ (mm)
  // and the joint-angle error (degrees).
  std::vector<float> truth_marker_error_mm;
  std::vector<float> truth_joint_angle_error_deg;

  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// Throws InputError when DIR has no session.toml or a result file is malformed (naming the file).
Report CollectSessionReport(const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace hamilton::report
