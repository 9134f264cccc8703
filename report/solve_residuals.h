#pragma once
// The solve's marker residual: the distance between each skeleton marker placed by forward
// kinematics of the solved pose (joints.csv) and the reconstructed marker of the same label, per
// frame. Frames whose pose is not finite count as not solved. Computed a frame at a time
// (SolveResidualDigest), so that a take of any length needs memory for the chart only.

#include <string>
#include <vector>

#include "core/io/text_io.h"
#include "core/skeleton.h"
#include "core/trajectories.h"
#include "report/chart_builder.h"
#include "report/report_data.h"

namespace hamilton::report {

class SolveResidualDigest {
 public:
  // `joints_segments`: joints.csv's segments (its rotation order); `marker_labels`: the markers
  // file's; `frames`: the frames compared (the fewer of the two files').
  SolveResidualDigest(const Skeleton& skeleton, const std::vector<std::string>& joints_segments,
                      const std::vector<std::string>& marker_labels, double rate_hz, int frames,
                      int max_points);
  // Take frame `frame`: its pose (joints.csv's order) and the markers of row `row` of `chunk`.
  void Add(int frame, const SkeletonPose& pose, const MarkerTrajectories& chunk, int row);
  // Adds the note (frames solved), the chart and the table to `section`.
  void Finish(Section* section) const;

 private:
  Skeleton skeleton_;            // a copy: the digest outlives the caller's
  std::vector<int> segment_of_;  // per joints.csv segment: its skeleton segment, -1 none
  std::vector<int> observed_;    // per skeleton marker: its column in the markers, -1 absent
  std::vector<std::string> names_;
  std::vector<double> sum_squares_;
  std::vector<int> counts_;
  int frames_, solved_ = 0;
  ChartBuilder chart_;
};

// Adds to `section` a chart of the residual per marker over time (mm), a table of its RMS per
// marker and a note with the frames not solved. Markers are matched by label; frames by index.
// The digest above fed the whole take.
void AddSolveResiduals(const Skeleton& skeleton, const JointsTake& joints,
                       const MarkerTrajectories& markers, int max_points, Section* section);

}  // namespace hamilton::report
