#pragma once
// Helpers of the gap-filling tests: trajectories from a function of time, gaps cut into them.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/trajectories.h"

namespace hamilton::testing {

// Markers `labels` at rate_hz over `frames`, marker m at position(m, t) (t in seconds), every
// sample measured (residual 0.5 mm, camera mask 3).
inline MarkerTrajectories MakeTrajectories(
    const std::vector<std::string>& labels, int frames, double rate_hz,
    const std::function<Eigen::Vector3d(int, double)>& position) {
  MarkerTrajectories x;
  x.rate_hz = rate_hz;
  x.labels = labels;
  x.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < x.num_markers(); ++m) x.Set(f, m, position(m, f / rate_hz), 0.0005f, 3);
  return x;
}

// Marks frames first .. last (inclusive) of marker m missing.
inline void CutGap(MarkerTrajectories* x, int m, int first, int last) {
  for (int f = first; f <= last; ++f) x->Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f, 0);
}

}  // namespace hamilton::testing
