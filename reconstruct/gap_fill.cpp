#include "reconstruct/gap_fill.h"

#include "core/error.h"

namespace hamilton {

std::string GapFillOptions::Check() const {
  if (max_gap_frames < 0) return "gap_fill.max_gap_frames must not be negative";
  return "";
}

namespace {

// Velocity (per frame) at sample f of marker m from its neighbours on one side or both.
Eigen::Vector3d VelocityAt(const MarkerTrajectories& x, int f, int m, int side) {
  const int other = f + side;
  if (other >= 0 && other < x.num_frames && x.Valid(other, m))
    return side > 0 ? Eigen::Vector3d(x.At(other, m) - x.At(f, m))
                    : Eigen::Vector3d(x.At(f, m) - x.At(other, m));
  return Eigen::Vector3d::Zero();
}

}  // namespace

GapFillSummary FillGaps(MarkerTrajectories* trajectories, const GapFillOptions& options) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  GapFillSummary summary;
  if (options.max_gap_frames == 0) return summary;
  MarkerTrajectories& x = *trajectories;
  for (int m = 0; m < x.num_markers(); ++m) {
    int last_valid = -1;
    for (int f = 0; f < x.num_frames; ++f) {
      if (!x.Valid(f, m)) continue;
      const int gap = f - last_valid - 1;
      if (last_valid >= 0 && gap > 0 && gap <= options.max_gap_frames) {
        const int a = last_valid, b = f;
        const Eigen::Vector3d pa = x.At(a, m), pb = x.At(b, m);
        // Velocities from the measured side of each end (per frame), scaled to the gap's span.
        const double span = b - a;
        const Eigen::Vector3d va = VelocityAt(x, a, m, -1) * span;
        const Eigen::Vector3d vb = VelocityAt(x, b, m, +1) * span;
        for (int g = a + 1; g < b; ++g) {
          const double s = (g - a) / span, s2 = s * s, s3 = s2 * s;
          const Eigen::Vector3d p = (2 * s3 - 3 * s2 + 1) * pa + (s3 - 2 * s2 + s) * va +
                                    (-2 * s3 + 3 * s2) * pb + (s3 - s2) * vb;
          x.Set(g, m, p, 0.0f, 0);
        }
        ++summary.gaps_filled;
        summary.samples_filled += gap;
      }
      last_valid = f;
    }
  }
  return summary;
}

}  // namespace hamilton
