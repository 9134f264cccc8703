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

// Pattern fill from `donor`; donor < 0: the best donor over `window` samples on each side.
std::vector<Eigen::Vector3d> FillPattern(const MarkerTrajectories& x, int m, int a, int b,
                                         int donor, int window);

// The gap following column `column` of `source` (same frames as x), offset so that it meets x's
// marker m at a and b: source(g) + (1 - s) (x_m(a) - source(a)) + s (x_m(b) - source(b)),
// s = (g - a) / (b - a). Empty when `source` is not valid in that column over a .. b.
std::vector<Eigen::Vector3d> FollowSource(const MarkerTrajectories& x, int m, int a, int b,
                                          const MarkerTrajectories& source, int column);

// Rigid-body fill from the markers of `body` (m itself and invalid ones are skipped); an empty
// body: the markers whose distance to m keeps an RMS change below auto_spread_m over `window`.
std::vector<Eigen::Vector3d> FillRigid(const MarkerTrajectories& x, int m, int a, int b,
                                       const std::vector<int>& body, int window,
                                       double auto_spread_m);

// RMS change of the distance |x_m - x_c| about its mean over up to `window` samples on each side
// of the gap where both are valid; infinity when c is not valid at a, b and throughout the gap,
// or m and c share no sample on a side or fewer than three in all.
double DistanceSpread(const MarkerTrajectories& x, int m, int c, int a, int b, int window);

}  // namespace hamilton::gap_fill
