#include "reconstruct/track_linking.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace hamilton {

std::string TrackLinkingOptions::Check() const {
  if (!(max_gap_s >= 0.0)) return "linking.max_gap_s must not be negative";
  if (!(gate_m > 0.0)) return "linking.gate_m must be positive";
  if (!(gate_growth_mps >= 0.0)) return "linking.gate_growth_mps must not be negative";
  if (min_track_frames < 1) return "linking.min_track_frames must be at least 1";
  return "";
}

namespace {

// The last observed position of a track and its velocity (per frame) from the last two.
struct TrackEnd {
  int frame = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

TrackEnd EndOf(const std::vector<std::vector<FramePoint>>& frames, const Track& track) {
  TrackEnd end;
  int f = track.last_frame();
  while (!track.Has(f)) --f;
  end.frame = f;
  end.position = frames[f][track.PointAt(f)].position;
  for (int g = f - 1; g >= track.first_frame; --g)
    if (track.Has(g)) {
      end.velocity = (end.position - frames[g][track.PointAt(g)].position) / double(f - g);
      break;
    }
  return end;
}

}  // namespace

std::vector<std::vector<int>> LinkTracks(const std::vector<std::vector<FramePoint>>& frames,
                                         const std::vector<Track>& tracks, double rate_hz,
                                         const TrackLinkingOptions& options) {
  CheckArgument(rate_hz > 0.0, "LinkTracks: rate_hz must be positive");
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  const double dt = 1.0 / rate_hz;
  const int max_gap = static_cast<int>(options.max_gap_s * rate_hz);
  std::vector<int> order;
  for (size_t t = 0; t < tracks.size(); ++t)
    if (tracks[t].NumObserved() >= options.min_track_frames) order.push_back(static_cast<int>(t));
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return tracks[x].first_frame < tracks[y].first_frame; });
  std::vector<std::vector<int>> columns;
  std::vector<TrackEnd> ends;
  for (int t : order) {
    const Track& track = tracks[t];
    const Eigen::Vector3d start = frames[track.first_frame][track.points[0]].position;
    int best = -1;
    double best_cost = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < columns.size(); ++c) {
      const int gap = track.first_frame - ends[c].frame;
      if (gap <= 0 || gap > max_gap + 1) continue;
      const Eigen::Vector3d predicted = ends[c].position + gap * ends[c].velocity;
      const double cost = (start - predicted).norm();
      const double gate = options.gate_m + options.gate_growth_mps * gap * dt;
      if (cost <= gate && cost < best_cost) {
        best_cost = cost;
        best = static_cast<int>(c);
      }
    }
    if (best < 0) {
      columns.push_back({t});
      ends.push_back(EndOf(frames, track));
    } else {
      columns[best].push_back(t);
      ends[best] = EndOf(frames, track);
    }
  }
  return columns;
}

}  // namespace hamilton
