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

// The peers of the regression (RigidFill::peers): the body, or with all_peers every marker but m
// seen at a, b and throughout the gap.
std::vector<int> Peers(const MarkerTrajectories& x, int m, int a, int b,
                       const std::vector<int>& markers, const RigidFill& rigid) {
  if (!rigid.all_peers) return markers;
  std::vector<int> peers;
  for (int c = 0; c < x.num_markers(); ++c) {
    bool valid = c != m;
    for (int f = a; f <= b && valid; ++f) valid = x.Valid(f, c);
    if (valid) peers.push_back(c);
  }
  return peers;
}

// Marker m (column 0) and its peers (columns 1..) in the body frame, at every frame within
// `reach` of a and b and throughout the gap where the body is seen (m only where it is measured);
// gap_frames[g - a - 1]: the body frame at gap frame g, for the fill. False when the body frame
// at a, b or a gap frame is degenerate.
bool LocalPositions(const MarkerTrajectories& x, int m, int a, int b,
                    const std::vector<int>& markers, const std::vector<int>& peers,
                    const RigidFitOptions& fit, int reach, MarkerTrajectories* local,
                    std::vector<Rigid3d>* gap_frames) {
  reach = std::max(reach, 1);
  local->labels = {x.labels[m]};
  for (int c : peers) local->labels.push_back(x.labels[c]);
  local->rate_hz = x.rate_hz;
  local->Resize(x.num_frames);
  for (int f = std::max(0, a - reach + 1); f <= std::min(x.num_frames - 1, b + reach - 1); ++f) {
    const std::optional<Rigid3d> frame = BodyFrame(x, markers, fit, a, f);
    if (!frame) {
      if (f >= a && f <= b) return false;
      continue;
    }
    if (f > a && f < b) gap_frames->push_back(*frame);
    const Rigid3d inverse = frame->Inverse();
    if (x.Valid(f, m)) local->Set(f, 0, inverse * x.At(f, m), 0.0f);
    for (size_t i = 0; i < peers.size(); ++i)
      if (x.Valid(f, peers[i]))
        local->Set(f, 1 + static_cast<int>(i), inverse * x.At(f, peers[i]), 0.0f);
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
  const std::vector<int> peers =
      rigid.peers.window > 1 ? Peers(x, m, a, b, markers, rigid) : std::vector<int>{};
  MarkerTrajectories local;
  std::vector<Rigid3d> gap_frames;
  if (!LocalPositions(x, m, a, b, markers, peers, fit,
                      std::max(rigid.rate_frames, rigid.peers.window), &local, &gap_frames))
    return {};
  const std::vector<Eigen::Vector3d> inside =
      InterpolateWithPeers(local, a, b, rigid.rate_frames, rigid.peers);
  std::vector<Eigen::Vector3d> out;
  for (int g = a + 1; g < b; ++g) out.push_back(gap_frames[g - a - 1] * inside[g - a - 1]);
  return out;
}

}  // namespace hamilton::gap_fill
