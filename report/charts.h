#pragma once
// Overview charts of a take: every frame up to a few thousand points, else a min/max envelope
// (report/chart_builder.h), so that a take of any length stays light in the page.

#include <string>
#include <vector>

#include "core/io/text_io.h"
#include "core/trajectories.h"
#include "report/chart_builder.h"
#include "report/report_data.h"

namespace hamilton::report {

// Frames per bin so that `frames` frames give at most `max_points` bins (>= 1).
int FramesPerBin(int frames, int max_points);

// A chart of full-rate series (one value per frame, NaN where there is none) at `rate_hz`, in at
// most `max_points` points (ChartBuilder fed every value).
Chart MakeChart(std::string title, std::string unit, double rate_hz, int max_points,
                std::vector<std::string> names, const std::vector<std::vector<float>>& series);

// Measured / filled / missing per marker, in at most `max_bins` bins.
StatusGrid MakeStatusGrid(const MarkerTrajectories& markers, int max_bins);

// The reconstruction residual of every marker over time, in mm (measured samples only). Of a take
// held whole (the report streams through MarkerDigest, report/marker_digest.h, which gives the
// same chart).
Chart ResidualChart(const MarkerTrajectories& markers, int max_points);

// The rays (cameras) behind every measured sample of every marker over time: the bits of its C3D
// camera mask, which holds cameras 1 to 7 only (the format's limit; the title says so).
Chart RaysChart(const MarkerTrajectories& markers, int max_points);

// Every joint's rotation (joints.csv, relative to its parent) as intrinsic "XYZ" Euler angles in
// degrees, kept continuous across frames: one chart per segment, series x, y, z. Fed a frame at a
// time; JointAngleCharts is this fed the whole take.
class JointAngleDigest {
 public:
  JointAngleDigest(const std::vector<std::string>& segments, double rate_hz, int frames,
                   int max_points);
  // The poses of take frames first_frame, first_frame + 1, ... (rotations in `segments` order).
  void Add(const std::vector<SkeletonPose>& poses, int first_frame);
  std::vector<Chart> Finish() const;

 private:
  struct Unwrap {
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    bool started = false;  // unwrap from the first frame with a rotation
  };
  std::vector<Unwrap> unwrap_;
  std::vector<ChartBuilder> charts_;
};
std::vector<Chart> JointAngleCharts(const JointsTake& joints, double rate_hz, int max_points);

}  // namespace hamilton::report
