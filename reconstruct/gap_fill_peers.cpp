// The slide of a gapped marker predicted from its peers (reconstruct/gap_fill.h): skin over a
// segment moves as a whole with the posture, so where the marker's position relative to its
// segment (rigid fill) or to its model position (model fill) changes, its peers' change too.
// A ridge regression of the marker's local position on its peers' local positions, fitted on
// the samples on both sides of the gap, carries the peers' movement into the gap.

#include <algorithm>

#include <Eigen/Dense>

#include "reconstruct/gap_fill_methods.h"

namespace hamilton::gap_fill {

namespace {

// The frames within `window` of a and b (outside the gap) where the target and every peer are
// valid: the regression's samples.
std::vector<int> TrainingFrames(const MarkerTrajectories& local, int a, int b, int window) {
  std::vector<int> frames;
  const int first = std::max(0, a - window + 1),
            last = std::min(local.num_frames - 1, b + window - 1);
  for (int f = first; f <= last; ++f) {
    if (f > a && f < b) continue;
    bool valid = true;
    for (int c = 0; c < local.num_markers() && valid; ++c) valid = local.Valid(f, c);
    if (valid) frames.push_back(f);
  }
  return frames;
}

// The peers' coordinates at f as one row (columns 1.. of `local`).
Eigen::RowVectorXd PeerRow(const MarkerTrajectories& local, int f) {
  Eigen::RowVectorXd row(3 * (local.num_markers() - 1));
  for (int c = 1; c < local.num_markers(); ++c) row.segment<3>(3 * (c - 1)) = local.At(f, c);
  return row;
}

}  // namespace

MarkerTrajectories PredictFromPeers(const MarkerTrajectories& local, int a, int b,
                                    const PeerRegression& regression) {
  MarkerTrajectories out;
  const int peers = local.num_markers() - 1;
  if (peers < 1 || regression.window < 2) return out;
  const std::vector<int> frames = TrainingFrames(local, a, b, regression.window);
  const int n = static_cast<int>(frames.size()), p = 3 * peers;
  if (n < regression.min_samples) return out;
  Eigen::MatrixXd z(n, p), y(n, 3);
  for (int i = 0; i < n; ++i) {
    z.row(i) = PeerRow(local, frames[i]);
    y.row(i) = local.At(frames[i], 0).transpose();
  }
  const Eigen::RowVectorXd z_mean = z.colwise().mean(), y_mean = y.colwise().mean();
  z.rowwise() -= z_mean;
  y.rowwise() -= y_mean;
  Eigen::MatrixXd gram = z.transpose() * z;
  const double trace = gram.trace();
  // Peers that keep their local positions to within min_spread_m RMS per coordinate carry no
  // information (a rigid body's own markers in its fitted frame: rounding only).
  if (!(trace > n * p * regression.min_spread_m * regression.min_spread_m)) return out;
  gram.diagonal().array() += regression.ridge * trace / p;
  const Eigen::MatrixXd coefficients = gram.ldlt().solve(z.transpose() * y);  // p x 3
  out.labels = {local.labels[0]};
  out.rate_hz = local.rate_hz;
  out.Resize(local.num_frames);
  for (int f = 0; f < local.num_frames; ++f) {
    bool valid = true;
    for (int c = 1; c <= peers && valid; ++c) valid = local.Valid(f, c);
    if (!valid) continue;
    const Eigen::RowVectorXd row = y_mean + (PeerRow(local, f) - z_mean) * coefficients;
    out.Set(f, 0, row.transpose(), 0.0f);
  }
  return out;
}

std::vector<Eigen::Vector3d> InterpolateWithPeers(const MarkerTrajectories& local, int a, int b,
                                                  int rate_frames,
                                                  const PeerRegression& regression) {
  if (regression.window > 1 && local.num_markers() > 1) {
    const MarkerTrajectories predicted = PredictFromPeers(local, a, b, regression);
    if (predicted.num_frames > 0) {
      std::vector<Eigen::Vector3d> inside = FollowSource(local, 0, a, b, predicted, 0, rate_frames);
      if (!inside.empty()) return inside;
    }
  }
  return Interpolate(local, 0, a, b, rate_frames);
}

std::vector<Eigen::Vector3d> FollowModel(const MarkerTrajectories& x, int m, int a, int b,
                                         const MarkerTrajectories& model,
                                         const std::vector<int>& peers, int rate_frames,
                                         const PeerRegression& regression) {
  for (int f = a; f <= b; ++f)
    if (!model.Valid(f, m)) return {};
  std::vector<int> seen;  // the peers measured and modelled at a, b and throughout the gap
  for (int c : peers) {
    bool valid = c != m;
    for (int f = a; f <= b && valid; ++f) valid = x.Valid(f, c) && model.Valid(f, c);
    if (valid) seen.push_back(c);
  }
  if (regression.window < 2 || seen.empty()) return FollowSource(x, m, a, b, model, m, rate_frames);
  MarkerTrajectories offsets;  // x - model of m (column 0) and its peers
  offsets.labels = {x.labels[m]};
  for (int c : seen) offsets.labels.push_back(x.labels[c]);
  offsets.rate_hz = x.rate_hz;
  offsets.Resize(x.num_frames);
  const int reach = std::max({rate_frames, regression.window, 1});
  for (int f = std::max(0, a - reach + 1); f <= std::min(x.num_frames - 1, b + reach - 1); ++f)
    for (int i = 0; i < offsets.num_markers(); ++i) {
      const int c = i == 0 ? m : seen[i - 1];
      if (x.Valid(f, c) && model.Valid(f, c)) offsets.Set(f, i, x.At(f, c) - model.At(f, c), 0.0f);
    }
  const std::vector<Eigen::Vector3d> inside =
      InterpolateWithPeers(offsets, a, b, rate_frames, regression);
  std::vector<Eigen::Vector3d> out;
  for (int g = a + 1; g < b; ++g) out.push_back(model.At(g, m) + inside[g - a - 1]);
  return out;
}

}  // namespace hamilton::gap_fill
