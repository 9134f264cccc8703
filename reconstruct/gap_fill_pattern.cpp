// Pattern gap filling: the gap follows a donor marker (reconstruct/gap_fill.h), the donor choice
// shared with the rigid-body fill, and the offset blend shared with the model fill.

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
                                          const MarkerTrajectories& source, int column) {
  for (int f = a; f <= b; ++f)
    if (!source.Valid(f, column)) return {};
  const Eigen::Vector3d offset_a = x.At(a, m) - source.At(a, column);
  const Eigen::Vector3d offset_b = x.At(b, m) - source.At(b, column);
  std::vector<Eigen::Vector3d> out;
  const double span = b - a;
  for (int g = a + 1; g < b; ++g) {
    const double s = (g - a) / span;
    out.push_back(source.At(g, column) + (1.0 - s) * offset_a + s * offset_b);
  }
  return out;
}

}  // namespace hamilton::gap_fill
