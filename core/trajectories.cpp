#include "core/trajectories.h"

#include <algorithm>

namespace hamilton {

MarkerGaps CountGaps(const MarkerTrajectories& trajectories, int marker) {
  MarkerGaps gaps;
  int run = 0;
  for (int f = 0; f < trajectories.num_frames; ++f) {
    if (trajectories.Valid(f, marker)) {
      run = 0;
      continue;
    }
    ++gaps.missing;
    if (run++ == 0) ++gaps.runs;
    gaps.longest_run = std::max(gaps.longest_run, run);
  }
  return gaps;
}

}  // namespace hamilton

namespace hamilton {

void TrajectoriesYUpToZUp(MarkerTrajectories* trajectories) {
  for (Eigen::Vector3d& p : trajectories->positions) p = Eigen::Vector3d(p.x(), -p.z(), p.y());
}

void TrajectoriesZUpToYUp(MarkerTrajectories* trajectories) {
  for (Eigen::Vector3d& p : trajectories->positions) p = Eigen::Vector3d(p.x(), p.z(), -p.y());
}

}  // namespace hamilton
