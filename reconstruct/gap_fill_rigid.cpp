// Rigid-body gap filling: the marker moves with three or more markers of its segment
// (reconstruct/gap_fill.h). The body's frame in every frame is its (optionally weighted) Kabsch fit
// (core/rigid_fit.h) from its shape at the gap's first end; the gapped marker's position in that
// frame is interpolated across the gap (as Vicon Nexus does), by a cubic Hermite curve through its
// local positions and their rates at the two ends, or linearly.

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/rigid_fit.h"
#include "reconstruct/gap_fill_methods.h"

namespace hamilton::gap_fill {

namespace {

// The markers of `body` (or, for an empty body, those that keep their distance to m) valid at a,
// b and throughout the gap.
std::vector<int> BodyMarkers(const MarkerTrajectories& x, int m, int a, int b,
                             const std::vector<int>& body, const RigidFill& rigid) {
  std::vector<int> out;
  if (body.empty()) {
    for (int c = 0; c < x.num_markers(); ++c)
      if (DistanceSpread(x, m, c, a, b, rigid.window) <= rigid.auto_spread_m) out.push_back(c);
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

// Weight of each body marker in the fit: 1 / (spread^2 + floor^2), its distance spread to m
// (DistanceSpread); every marker weighs the same without a floor or when a spread is unknown.
std::vector<double> BodyWeights(const MarkerTrajectories& x, int m, int a, int b,
                                const std::vector<int>& markers, const RigidFill& rigid) {
  std::vector<double> weights(markers.size(), 1.0);
  if (!(rigid.weight_floor_m > 0.0)) return weights;
  for (size_t i = 0; i < markers.size(); ++i) {
    const double spread = DistanceSpread(x, m, markers[i], a, b, rigid.window);
    if (!std::isfinite(spread)) return std::vector<double>(markers.size(), 1.0);
    weights[i] = 1.0 / (spread * spread + rigid.weight_floor_m * rigid.weight_floor_m);
  }
  return weights;
}

// The body's frame at f: the fit that carries its shape at `reference` onto frame f; nullopt
// when a marker is missing at f or the body is degenerate (collinear).
std::optional<Rigid3d> BodyFrame(const MarkerTrajectories& x, const std::vector<int>& markers,
                                 const RigidFitOptions& fit, int reference, int f) {
  std::vector<Eigen::Vector3d> from, to;
  for (int c : markers) {
    if (!x.Valid(f, c)) return std::nullopt;
    from.push_back(x.At(reference, c));
    to.push_back(x.At(f, c));
  }
  return FitRigid(from, to, fit);
}

// Marker m in the body frame: at a and b, and (for the rates) at up to `context` consecutive
// samples beyond each end where m and the whole body are seen. False for a degenerate body.
bool LocalEnds(const MarkerTrajectories& x, int m, int a, int b, const std::vector<int>& markers,
               const RigidFitOptions& fit, int context, MarkerTrajectories* local) {
  context = std::max(context, 1);
  local->labels = {x.labels[m]};
  local->Resize(x.num_frames);
  for (const auto& [end, side] : {std::pair{a, -1}, std::pair{b, +1}}) {
    for (int k = 0, f = end; k < context && f >= 0 && f < x.num_frames && x.Valid(f, m);
         ++k, f += side) {
      const std::optional<Rigid3d> frame = BodyFrame(x, markers, fit, a, f);
      if (!frame) {
        if (f == end) return false;
        break;
      }
      local->Set(f, 0, frame->Inverse() * x.At(f, m), 0.0f);
    }
  }
  return true;
}

}  // namespace

std::vector<Eigen::Vector3d> FillRigid(const MarkerTrajectories& x, int m, int a, int b,
                                       const std::vector<int>& body, const RigidFill& rigid) {
  const std::vector<int> markers = BodyMarkers(x, m, a, b, body, rigid);
  if (markers.size() < 3) return {};
  RigidFitOptions fit;
  fit.weights = BodyWeights(x, m, a, b, markers, rigid);
  MarkerTrajectories local;
  if (!LocalEnds(x, m, a, b, markers, fit, rigid.rate_frames, &local)) return {};
  const std::vector<Eigen::Vector3d> inside = Interpolate(local, 0, a, b, rigid.rate_frames);
  std::vector<Eigen::Vector3d> out;
  for (int g = a + 1; g < b; ++g) {
    const std::optional<Rigid3d> frame = BodyFrame(x, markers, fit, a, g);
    if (!frame) return {};
    out.push_back(*frame * inside[g - a - 1]);
  }
  return out;
}

}  // namespace hamilton::gap_fill
