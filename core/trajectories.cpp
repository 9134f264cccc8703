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

MarkerTrajectories SelectMarkers(const MarkerTrajectories& trajectories,
                                 const std::vector<int>& keep) {
  MarkerTrajectories out;
  out.rate_hz = trajectories.rate_hz;
  out.first_frame = trajectories.first_frame;
  for (int m : keep) out.labels.push_back(trajectories.labels.at(static_cast<size_t>(m)));
  out.Resize(trajectories.num_frames);
  for (int f = 0; f < trajectories.num_frames; ++f)
    for (size_t k = 0; k < keep.size(); ++k) {
      const size_t from = trajectories.Index(f, keep[k]), to = out.Index(f, static_cast<int>(k));
      out.positions[to] = trajectories.positions[from];
      out.residuals[to] = trajectories.residuals[from];
      out.camera_masks[to] = trajectories.camera_masks[from];
    }
  return out;
}

void TrajectoriesZUpToYUp(MarkerTrajectories* trajectories) {
  for (Eigen::Vector3d& p : trajectories->positions) p = Eigen::Vector3d(p.x(), p.z(), -p.y());
}

}  // namespace hamilton
