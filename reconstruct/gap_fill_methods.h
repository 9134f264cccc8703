#pragma once
// The gap-filling methods of reconstruct/gap_fill.h on one gap: marker m missing in frames
// a+1 .. b-1 of x, valid at a and b. Each returns the b - a - 1 filled positions (metres), or an
// empty vector when it cannot fill this gap (no donor, no body). Internal to reconstruct/.

#include <vector>

#include <Eigen/Core>

#include "core/trajectories.h"

namespace hamilton::gap_fill {

// Cubic (degree 3) or quintic (degree 5) Hermite interpolation with end derivatives from
// least-squares polynomials through up to `context` valid samples on each side.
std::vector<Eigen::Vector3d> FillHermite(const MarkerTrajectories& x, int m, int a, int b,
                                         int degree, int context);

// A slowly varying quantity across the gap (a local position, an offset): the cubic Hermite curve
// from its values at a and b with end rates from least-squares lines through up to `rate_frames`
// valid samples on each side, each rate shrunk toward the straight line's by how little it stands
// out of its samples' noise; with rate_frames < 2 the straight line from a to b.
std::vector<Eigen::Vector3d> Interpolate(const MarkerTrajectories& x, int m, int a, int b,
                                         int rate_frames);

// Pattern fill from `donor`; donor < 0: the best donor over `window` samples on each side.
std::vector<Eigen::Vector3d> FillPattern(const MarkerTrajectories& x, int m, int a, int b,
                                         int donor, int window);

// The gap following column `column` of `source` (same frames as x), offset so that it meets x's
// marker m at a and b: source(g) + o(g), the offset o = x_m - source interpolated across the gap
// from its values at a and b (Interpolate with `rate_frames`: for rate_frames < 2,
// (1 - s) o(a) + s o(b), s = (g - a) / (b - a)). Empty when `source` is not valid in that column
// over a .. b.
std::vector<Eigen::Vector3d> FollowSource(const MarkerTrajectories& x, int m, int a, int b,
                                          const MarkerTrajectories& source, int column,
                                          int rate_frames = 0);

// The regression of a gapped marker's local position on its peers' (GapFillOptions::peer_*).
struct PeerRegression {
  int window = 0;        // samples on each side of the gap it is fitted on; < 2: off
  double ridge = 1.0;    // ridge penalty, a fraction of the peers' mean variance per coordinate
  int min_samples = 20;  // fewer training samples: no regression
  double min_spread_m = 1e-5;  // peers varying less (RMS per coordinate): no regression
};

// `local`: column 0 a marker's local position (its position in its segment's frame, or its offset
// to its model position), missing over the gap a+1 .. b-1; columns 1.. its peers' local positions.
// The ridge regression y = mean + B (z - mean) of column 0 on the peers' coordinates z, fitted on
// the frames within regression.window of a and b (outside the gap) where all are valid; returns
// one column holding the prediction wherever every peer is valid, or no frames (num_frames 0)
// with fewer than regression.min_samples training frames, no peer, or peers that do not vary
// (by more than regression.min_spread_m RMS per coordinate over the training frames).
MarkerTrajectories PredictFromPeers(const MarkerTrajectories& local, int a, int b,
                                    const PeerRegression& regression);

// Column 0 of `local` across the gap: the peers' prediction (PredictFromPeers) plus the offset
// between the marker and the prediction interpolated from a to b (FollowSource with
// rate_frames); without a prediction (regression off, no peers, too few samples) Interpolate.
std::vector<Eigen::Vector3d> InterpolateWithPeers(const MarkerTrajectories& local, int a, int b,
                                                  int rate_frames,
                                                  const PeerRegression& regression);

// Model fill: model column m plus the offset x_m - model_m across the gap, the offset interpolated
// with the peers' offsets (InterpolateWithPeers; peers: markers of x, model valid at theirs)
// or, without peers or regression, as FollowSource. Empty when the model misses m over a .. b.
std::vector<Eigen::Vector3d> FollowModel(const MarkerTrajectories& x, int m, int a, int b,
                                         const MarkerTrajectories& model,
                                         const std::vector<int>& peers, int rate_frames,
                                         const PeerRegression& regression);

// How rigid-body fill finds its body and moves the marker with it (GapFillOptions::rigid_*).
struct RigidFill {
  int window = 100;              // selection_frames: samples each side for spreads
  double auto_spread_m = 0.003;  // an empty body: the markers within this spread
  int rate_frames = 0;           // samples each side for the local rates (a line); < 2: linear
  double weight_floor_m = 0.0;   // weights 1 / (spread^2 + floor^2); 0: equal weights
  PeerRegression peers;          // the local position predicted from the body's (window 0: off)
  bool all_peers = true;         // peers: every marker seen over the gap, not the body alone
};

// Rigid-body fill from the markers of `body` (m itself and invalid ones are skipped); an empty
// body: the markers whose distance to m keeps an RMS change below rigid.auto_spread_m over
// rigid.window. Each frame's body frame is the weighted fit of the body's shape at a; the
// marker's local position goes from its value at a to its value at b (cubic Hermite with the
// rates of lines through rigid.rate_frames local samples each side, or linearly), carried by
// that frame.
std::vector<Eigen::Vector3d> FillRigid(const MarkerTrajectories& x, int m, int a, int b,
                                       const std::vector<int>& body, const RigidFill& rigid);

// RMS change of the distance |x_m - x_c| about its mean over up to `window` samples on each side
// of the gap where both are valid; infinity when c is not valid at a, b and throughout the gap,
// or m and c share no sample on a side or fewer than three in all.
double DistanceSpread(const MarkerTrajectories& x, int m, int c, int a, int b, int window);

}  // namespace hamilton::gap_fill
