#include "reconstruct/tracking.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <flann/flann.hpp>

#include "core/error.h"

namespace hamilton {

std::string TrackingOptions::Check() const {
  if (!(min_gate_m > 0.0)) return "tracking.min_gate_m must be positive";
  if (!(max_speed_mps > 0.0)) return "tracking.max_speed_mps must be positive";
  if (!(max_accel_mps2 >= 0.0)) return "tracking.max_accel_mps2 must not be negative";
  if (max_coast_frames < 0) return "tracking.max_coast_frames must not be negative";
  return "";
}

int Track::NumObserved() const {
  return static_cast<int>(
      std::count_if(points.begin(), points.end(), [](int p) { return p >= 0; }));
}

namespace {

// The tracker's view of an active track: its last two observations.
struct ActiveTrack {
  int track = 0;
  int last_frame = 0;  // frame of the last observation
  Eigen::Vector3d last = Eigen::Vector3d::Zero();
  bool has_velocity = false;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // metres per frame
};

struct Pair {
  int active = 0;
  int point = 0;
  double ratio = 0.0;  // distance / gate
};

// Frames of at most this many (points x queries) are searched by the x-sorted scan below, larger
// ones with a k-d tree (which breaks ties of equal distances its own way).
constexpr size_t kExhaustiveSearchMax = 8192;

// The points a prediction may take lie within its gate: only they are looked at, found in a
// window of the points sorted by x. Candidates are kept within the gate widened by this factor,
// so that rounding never drops one that the gate test (distance / gate <= 1) would accept.
constexpr double kGateSlack = 1.0 + 1e-6;

// The frame's points in order of x (non-finite x left out: they are never the nearest).
void SortByX(const std::vector<FramePoint>& frame, std::vector<int>* order,
             std::vector<double>* xs) {
  order->clear();
  for (int i = 0; i < static_cast<int>(frame.size()); ++i)
    if (std::isfinite(frame[i].position.x())) order->push_back(i);
  std::sort(order->begin(), order->end(), [&](int a, int b) {
    const double xa = frame[a].position.x(), xb = frame[b].position.x();
    return xa < xb || (xa == xb && a < b);
  });
  xs->resize(order->size());
  for (size_t j = 0; j < order->size(); ++j) (*xs)[j] = frame[(*order)[j]].position.x();
}

// The k nearest points of `frame` to `query` within `radius` of it, nearest first (equal
// distances: lower index first), from the window of the x-sorted points (order, xs) within
// `radius` of the query's x; into (*indices, *squared_distances), resized to k, -1 / infinity in
// the slots beyond the points found. Within the radius these are the exhaustive search's k nearest
// (a point nearer than one within the radius lies within it too).
void NearestWithin(const std::vector<FramePoint>& frame, const std::vector<int>& order,
                   const std::vector<double>& xs, const Eigen::Vector3d& query, double radius,
                   int k, std::vector<int>* indices, std::vector<double>* squared_distances) {
  indices->assign(k, -1);
  squared_distances->assign(k, std::numeric_limits<double>::infinity());
  const double max_d2 = radius * radius;
  const auto first = std::lower_bound(xs.begin(), xs.end(), query.x() - radius);
  for (size_t j = first - xs.begin(); j < xs.size() && xs[j] <= query.x() + radius; ++j) {
    const int i = order[j];
    const double d2 = (frame[i].position - query).squaredNorm();
    if (!(d2 <= max_d2)) continue;
    // Before slot s when nearer, or as near with a lower index (the exhaustive scan's order);
    // empty slots hold infinity.
    const auto before = [&](int s) {
      return d2 < (*squared_distances)[s] || (d2 == (*squared_distances)[s] && i < (*indices)[s]);
    };
    if (!before(k - 1)) continue;
    int slot = k - 1;  // insertion into the sorted k best
    while (slot > 0 && before(slot - 1)) {
      (*squared_distances)[slot] = (*squared_distances)[slot - 1];
      (*indices)[slot] = (*indices)[slot - 1];
      --slot;
    }
    (*squared_distances)[slot] = d2;
    (*indices)[slot] = i;
  }
}

// Scratch of NearestPoints, kept from frame to frame.
struct NearestScratch {
  std::vector<int> order;
  std::vector<double> xs;
};

// Nearest points of `frame` to `queries` within each query's gate, k per query: an x-sorted scan
// for small frames, else a FLANN k-d tree with exact search (all k nearest, the caller gates).
void NearestPoints(const std::vector<FramePoint>& frame,
                   const std::vector<Eigen::Vector3d>& queries, const std::vector<double>& gates,
                   int k, NearestScratch* scratch, std::vector<std::vector<int>>* indices,
                   std::vector<std::vector<double>>* squared_distances) {
  if (frame.size() * queries.size() <= kExhaustiveSearchMax) {
    indices->resize(queries.size());
    squared_distances->resize(queries.size());
    SortByX(frame, &scratch->order, &scratch->xs);
    for (size_t q = 0; q < queries.size(); ++q)
      NearestWithin(frame, scratch->order, scratch->xs, queries[q], kGateSlack * gates[q], k,
                    &(*indices)[q], &(*squared_distances)[q]);
    return;
  }
  std::vector<double> data(frame.size() * 3);
  for (size_t i = 0; i < frame.size(); ++i)
    for (int d = 0; d < 3; ++d) data[3 * i + d] = frame[i].position[d];
  std::vector<double> query(queries.size() * 3);
  for (size_t i = 0; i < queries.size(); ++i)
    for (int d = 0; d < 3; ++d) query[3 * i + d] = queries[i][d];
  flann::Matrix<double> data_matrix(data.data(), frame.size(), 3);
  flann::Matrix<double> query_matrix(query.data(), queries.size(), 3);
  flann::Index<flann::L2<double>> index(data_matrix, flann::KDTreeSingleIndexParams(8));
  index.buildIndex();
  index.knnSearch(query_matrix, *indices, *squared_distances, k,
                  flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
}

}  // namespace

std::vector<Track> TrackPoints(const std::vector<std::vector<FramePoint>>& frames, double rate_hz,
                               const TrackingOptions& options, TrackingSummary* summary) {
  CheckArgument(rate_hz > 0.0, "TrackPoints: rate_hz must be positive");
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const double dt = 1.0 / rate_hz;
  std::vector<Track> tracks;
  std::vector<ActiveTrack> active;
  std::vector<std::vector<int>> indices;  // nearest points of each prediction, reused
  std::vector<std::vector<double>> d2;
  NearestScratch scratch;
  for (int f = 0; f < static_cast<int>(frames.size()); ++f) {
    const std::vector<FramePoint>& points = frames[f];
    // Tracks that coasted too long end.
    std::erase_if(active, [&](const ActiveTrack& a) {
      return f - a.last_frame > options.max_coast_frames + 1;
    });
    std::vector<char> taken(points.size(), 0);
    if (!points.empty() && !active.empty()) {
      std::vector<Eigen::Vector3d> predictions;
      std::vector<double> gates;
      for (const ActiveTrack& a : active) {
        const int steps = f - a.last_frame;
        const double elapsed = steps * dt;
        if (a.has_velocity) {
          predictions.push_back(a.last + steps * a.velocity);
          gates.push_back(options.min_gate_m + 0.5 * options.max_accel_mps2 * elapsed * elapsed);
        } else {
          predictions.push_back(a.last);
          gates.push_back(options.min_gate_m + options.max_speed_mps * elapsed);
        }
      }
      NearestPoints(points, predictions, gates, std::min<int>(4, static_cast<int>(points.size())),
                    &scratch, &indices, &d2);
      // Established tracks (with a velocity) choose first, then newborn ones.
      for (int pass = 0; pass < 2; ++pass) {
        std::vector<Pair> pairs;
        for (size_t t = 0; t < active.size(); ++t) {
          if (active[t].has_velocity != (pass == 0)) continue;
          for (size_t k = 0; k < indices[t].size(); ++k) {
            const int p = indices[t][k];
            if (p < 0 || taken[p]) continue;
            const double ratio = std::sqrt(d2[t][k]) / gates[t];
            if (ratio <= 1.0) pairs.push_back({static_cast<int>(t), p, ratio});
          }
        }
        std::sort(pairs.begin(), pairs.end(),
                  [](const Pair& x, const Pair& y) { return x.ratio < y.ratio; });
        std::vector<char> matched(active.size(), 0);
        for (const Pair& pair : pairs) {
          if (matched[pair.active] || taken[pair.point]) continue;
          matched[pair.active] = 1;
          taken[pair.point] = 1;
          ActiveTrack& a = active[pair.active];
          Track& track = tracks[a.track];
          track.points.resize(f - track.first_frame + 1, -1);
          track.points.back() = pair.point;
          const Eigen::Vector3d& p = points[pair.point].position;
          a.velocity = (p - a.last) / static_cast<double>(f - a.last_frame);
          a.has_velocity = true;
          a.last = p;
          a.last_frame = f;
        }
      }
    }
    for (size_t p = 0; p < points.size(); ++p) {
      if (taken[p]) continue;
      Track track;
      track.first_frame = f;
      track.points = {static_cast<int>(p)};
      active.push_back(
          {static_cast<int>(tracks.size()), f, points[p].position, false, Eigen::Vector3d::Zero()});
      tracks.push_back(std::move(track));
    }
  }
  if (summary) {
    summary->tracks = static_cast<int>(tracks.size());
    long frames_total = 0;
    int longer = 0;
    for (const Track& t : tracks) {
      frames_total += t.NumObserved();
      if (t.points.size() > 1) ++longer;
    }
    summary->tracks_longer_than_one_frame = longer;
    summary->mean_track_frames =
        tracks.empty() ? 0.0 : static_cast<double>(frames_total) / tracks.size();
  }
  return tracks;
}

}  // namespace hamilton
