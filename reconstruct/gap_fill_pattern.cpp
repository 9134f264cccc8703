// Pattern gap filling: the gap follows a donor marker (reconstruct/gap_fill.h), the donor choice
// shared with the rigid-body fill, and the offset blend shared with the model fill.

#include <algorithm>
#include <cmath>
#include <limits>

#include "reconstruct/gap_fill_methods.h"

namespace hamilton::gap_fill {

double DistanceSpread(const MarkerTrajectories& x, int m, int c, int a, int b, int window) {
  const double inf = std::numeric_limits<double>::infinity();
  if (c == m) return inf;
  for (int f = a; f <= b; ++f)
    if (!x.Valid(f, c)) return inf;
  double sum = 0.0, sum2 = 0.0;
  int count = 0;
  for (int side : {-1, +1}) {
    int used = 0;
    for (int k = 0; k < window; ++k) {
      const int f = side < 0 ? a - k : b + k;
      if (f < 0 || f >= x.num_frames) break;
      if (!x.Valid(f, m) || !x.Valid(f, c)) continue;
      const double d = (x.At(f, m) - x.At(f, c)).norm();
      sum += d;
      sum2 += d * d;
      ++used;
    }
    if (used < 1) return inf;
    count += used;
  }
  if (count < 3) return inf;
  const double mean = sum / count;
  return std::sqrt(std::max(0.0, sum2 / count - mean * mean));
}

std::vector<Eigen::Vector3d> FillPattern(const MarkerTrajectories& x, int m, int a, int b,
                                         int donor, int window) {
  if (donor < 0) {
    double best = std::numeric_limits<double>::infinity();
    for (int c = 0; c < x.num_markers(); ++c) {
      const double spread = DistanceSpread(x, m, c, a, b, window);
      if (spread < best) best = spread, donor = c;
    }
    if (donor < 0) return {};
  }
  if (donor == m) return {};
  return FollowSource(x, m, a, b, x, donor);
}

std::vector<Eigen::Vector3d> FollowSource(const MarkerTrajectories& x, int m, int a, int b,
                                          const MarkerTrajectories& source, int column,
                                          int rate_frames) {
  for (int f = a; f <= b; ++f)
    if (!source.Valid(f, column)) return {};
  MarkerTrajectories offset;  // x_m - source at a, b and up to rate_frames samples beyond each
  offset.labels = {x.labels[m]};
  offset.Resize(x.num_frames);
  for (const auto& [end, side] : {std::pair{a, -1}, std::pair{b, +1}})
    for (int k = 0, f = end; k < std::max(rate_frames, 1) && f >= 0 && f < x.num_frames &&
                             x.Valid(f, m) && source.Valid(f, column);
         ++k, f += side)
      offset.Set(f, 0, x.At(f, m) - source.At(f, column), 0.0f);
  const std::vector<Eigen::Vector3d> inside = Interpolate(offset, 0, a, b, rate_frames);
  std::vector<Eigen::Vector3d> out;
  for (int g = a + 1; g < b; ++g) out.push_back(source.At(g, column) + inside[g - a - 1]);
  return out;
}

}  // namespace hamilton::gap_fill
