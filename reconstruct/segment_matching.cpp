#include "reconstruct/segment_matching.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/rigid_fit.h"

namespace hamilton {

std::string SegmentMatchOptions::Check() const {
  if (!(distance_tolerance_m > 0.0)) return "segment.distance_tolerance_m must be positive";
  if (!(gate_m > 0.0)) return "segment.gate_m must be positive";
  if (max_hypotheses < 1) return "segment.max_hypotheses must be at least 1";
  return "";
}

namespace {

using Points = std::vector<Eigen::Vector3d>;

Eigen::MatrixXd DistanceMatrix(const Points& points) {
  const int n = static_cast<int>(points.size());
  Eigen::MatrixXd d(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) d(i, j) = (points[i] - points[j]).norm();
  return d;
}

// Kabsch fit of the matched markers to their points, nullopt when degenerate.
std::optional<Rigid3d> FitMatches(const Points& markers, const Points& points,
                                  const std::vector<int>& point_of_marker) {
  Points from, to;
  for (size_t m = 0; m < markers.size(); ++m)
    if (point_of_marker[m] >= 0) {
      from.push_back(markers[m]);
      to.push_back(points[point_of_marker[m]]);
    }
  return FitRigid(from, to);
}

// Completes the triple's matches: every other marker takes the nearest free point within the
// gate of its prediction, nearest first.
void MatchRemaining(const Points& markers, const Points& points, const Rigid3d& world_from_segment,
                    double gate, std::vector<int>* point_of_marker) {
  struct Pair {
    double d;
    int marker, point;
  };
  std::vector<Pair> pairs;
  for (size_t m = 0; m < markers.size(); ++m) {
    if ((*point_of_marker)[m] >= 0) continue;
    const Eigen::Vector3d p = world_from_segment * markers[m];
    for (size_t i = 0; i < points.size(); ++i) {
      const double d = (points[i] - p).norm();
      if (d <= gate) pairs.push_back({d, static_cast<int>(m), static_cast<int>(i)});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.d < b.d; });
  std::vector<char> used(points.size(), 0);
  for (int i : *point_of_marker)
    if (i >= 0) used[i] = 1;
  for (const Pair& pair : pairs) {
    if (used[pair.point] || (*point_of_marker)[pair.marker] >= 0) continue;
    (*point_of_marker)[pair.marker] = pair.point;
    used[pair.point] = 1;
  }
}

// The hypothesis that starts from markers (a, b, c) at points (i, j, k).
std::optional<SegmentHypothesis> Verify(const Points& markers, const Points& points,
                                        const std::array<int, 3>& triple,
                                        const std::array<int, 3>& match,
                                        const SegmentMatchOptions& options) {
  SegmentHypothesis h;
  h.point_of_marker.assign(markers.size(), -1);
  for (int n = 0; n < 3; ++n) h.point_of_marker[triple[n]] = match[n];
  std::optional<Rigid3d> fit = FitMatches(markers, points, h.point_of_marker);
  if (!fit) return std::nullopt;
  MatchRemaining(markers, points, *fit, options.gate_m, &h.point_of_marker);
  fit = FitMatches(markers, points, h.point_of_marker);
  if (!fit) return std::nullopt;
  h.world_from_segment = *fit;
  double sum_sq = 0.0;
  for (size_t m = 0; m < markers.size(); ++m) {
    if (h.point_of_marker[m] < 0) continue;
    const double d2 = (*fit * markers[m] - points[h.point_of_marker[m]]).squaredNorm();
    // The refit may move a match out of the gate: the hypothesis is then inconsistent.
    if (d2 > options.gate_m * options.gate_m) return std::nullopt;
    sum_sq += d2;
    ++h.matched;
  }
  h.rms_m = std::sqrt(sum_sq / h.matched);
  return h;
}

}  // namespace

std::vector<SegmentHypothesis> MatchSegment(const Points& markers, const Points& points,
                                            const SegmentMatchOptions& options) {
  CheckArgument(markers.size() >= 3, "MatchSegment: a segment needs at least three markers");
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), "MatchSegment: " + problem);
  const Eigen::MatrixXd d = DistanceMatrix(points);
  const int n = static_cast<int>(points.size()), num_markers = static_cast<int>(markers.size());
  const double tol = options.distance_tolerance_m;
  std::vector<SegmentHypothesis> hypotheses;
  std::set<std::vector<int>> seen;
  // Every marker triple starts hypotheses, so that any three visible markers find the segment.
  for (int a = 0; a < num_markers; ++a)
    for (int b = a + 1; b < num_markers; ++b)
      for (int c = b + 1; c < num_markers; ++c) {
        const double ab = (markers[a] - markers[b]).norm(), ac = (markers[a] - markers[c]).norm(),
                     bc = (markers[b] - markers[c]).norm();
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            if (j == i || std::abs(d(i, j) - ab) > tol) continue;
            for (int k = 0; k < n; ++k) {
              if (k == i || k == j || std::abs(d(i, k) - ac) > tol || std::abs(d(j, k) - bc) > tol)
                continue;
              std::optional<SegmentHypothesis> h =
                  Verify(markers, points, {a, b, c}, {i, j, k}, options);
              if (h && seen.insert(h->point_of_marker).second) hypotheses.push_back(*h);
            }
          }
      }
  std::sort(hypotheses.begin(), hypotheses.end(),
            [](const SegmentHypothesis& x, const SegmentHypothesis& y) {
              return x.matched != y.matched ? x.matched > y.matched : x.rms_m < y.rms_m;
            });
  if (hypotheses.size() > static_cast<size_t>(options.max_hypotheses))
    hypotheses.resize(options.max_hypotheses);
  return hypotheses;
}

}  // namespace hamilton
