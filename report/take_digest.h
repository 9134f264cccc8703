#pragma once
// One pass over a take's per-frame results, a chunk of frames at a time, for the report of a take
// of any length in bounded memory (docs/report.md, "Long takes"): results/markers.c3d or .trc
// (core/io/marker_stream.h) and results/joints.csv (core/io/joints_stream.h) are read side by
// side, and every figure is summed over all frames (report/marker_digest.h,
// report/solve_residuals.h, JointAngleDigest in report/charts.h). Only what is drawn is
// decimated: the charts' envelopes and the 3D scene, which keeps every frame up to
// scene_max_frames and every k-th frame above (SceneFrameStep in report/scene.h).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/io/fills_csv.h"
#include "core/skeleton.h"
#include "report/charts.h"
#include "report/marker_digest.h"
#include "report/report_data.h"
#include "report/solve_residuals.h"

namespace hamilton::report {

struct TakeDigestOptions {
  int chunk_frames = 2400;       // frames read at a time (the results do not depend on it)
  int chart_points = 2000;       // points per series of a chart
  int status_bins = 1500;        // time bins of the marker x time picture
  int scene_max_frames = 14400;  // frames of the 3D view at most (a minute at 240 Hz)

  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// The files of the take: empty paths for those that do not exist. joints.csv is read only with a
// skeleton.
struct TakeFiles {
  std::filesystem::path markers;  // results/markers.c3d or .trc
  std::filesystem::path joints;   // results/joints.csv
  const Skeleton* skeleton = nullptr;
  std::optional<std::vector<FillRecord>> fills;  // results/fills.csv
  bool joint_angle_charts = false;  // chart joints.csv's rotations (no results/angles.csv)
  double rate_hz = 0.0;             // the session's (the scene's and the joint angles' time)
};

struct TakeDigest {
  // The markers file's, when there is one.
  std::vector<std::string> labels;
  int marker_frames = 0;
  double marker_rate_hz = 0.0;
  std::optional<MarkerDigest> markers;
  int joint_frames = 0;
  std::optional<JointAngleDigest> joint_angles;
  std::optional<SolveResidualDigest> solve;  // markers, joints and skeleton
  Scene scene;  // markers and segment origins (no model, cameras or volume yet)
};

// Throws InputError naming the file and the place on a malformed file.
TakeDigest DigestTake(const TakeFiles& files, const TakeDigestOptions& options);

}  // namespace hamilton::report
