#pragma once
// The solve's marker residual: the distance between each skeleton marker placed by forward
// kinematics of the solved pose (joints.csv) and the reconstructed marker of the same label, per
// frame. Frames whose pose is not finite count as not solved.

#include "core/io/text_io.h"
#include "core/skeleton.h"
#include "core/trajectories.h"
#include "report/report_data.h"

namespace hamilton::report {

// Adds to `section` a chart of the residual per marker over time (mm), a table of its RMS per
// marker and a note with the frames not solved. Markers are matched by label; frames by index.
void AddSolveResiduals(const Skeleton& skeleton, const JointsTake& joints,
                       const MarkerTrajectories& markers, int max_points, Section* section);

}  // namespace hamilton::report
