// Rigid-body gap filling: the marker moves with three or more markers of its segment
// (reconstruct/gap_fill.h), one Kabsch fit per gap frame and end (core/rigid_fit.h).

#include <optional>

#include "core/rigid_fit.h"
#include "reconstruct/gap_fill_methods.h"

namespace hamilton::gap_fill {

namespace {

// The markers of `body` (or, for an empty body, those that keep their distance to m) valid at a,
// b and throughout the gap.
std::vector<int> BodyMarkers(const MarkerTrajectories& x, int m, int a, int b,
                             const std::vector<int>& body, int window, double auto_spread_m) {
  std::vector<int> out;
  if (body.empty()) {
    for (int c = 0; c < x.num_markers(); ++c)
      if (DistanceSpread(x, m, c, a, b, window) <= auto_spread_m) out.push_back(c);
    return out;
  }
  for (int c : body) {
    if (c == m) continue;
    bool valid = true;
    for (int f = a; f <= b && valid; ++f) valid = x.Valid(f, c);
    if (valid) out.push_back(c);
  }
  return out;
}

// Where the body carries marker m's position at `reference` in frame g; nullopt for a
// degenerate (collinear) body.
std::optional<Eigen::Vector3d> Carry(const MarkerTrajectories& x, int m,
                                     const std::vector<int>& markers, int reference, int g) {
  std::vector<Eigen::Vector3d> from, to;
  for (int c : markers) {
    from.push_back(x.At(reference, c));
    to.push_back(x.At(g, c));
  }
  const std::optional<Rigid3d> g_from_reference = FitRigid(from, to);
  if (!g_from_reference) return std::nullopt;
  return *g_from_reference * x.At(reference, m);
}

}  // namespace

std::vector<Eigen::Vector3d> FillRigid(const MarkerTrajectories& x, int m, int a, int b,
                                       const std::vector<int>& body, int window,
                                       double auto_spread_m) {
  const std::vector<int> markers = BodyMarkers(x, m, a, b, body, window, auto_spread_m);
  if (markers.size() < 3) return {};
  std::vector<Eigen::Vector3d> out;
  const double span = b - a;
  for (int g = a + 1; g < b; ++g) {
    const std::optional<Eigen::Vector3d> from_a = Carry(x, m, markers, a, g);
    const std::optional<Eigen::Vector3d> from_b = Carry(x, m, markers, b, g);
    if (!from_a || !from_b) return {};
    const double s = (g - a) / span;
    out.push_back((1.0 - s) * *from_a + s * *from_b);
  }
  return out;
}

}  // namespace hamilton::gap_fill
