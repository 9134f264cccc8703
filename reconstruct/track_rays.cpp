#include "reconstruct/track_rays.h"

#include <algorithm>

#include "core/error.h"

namespace hamilton {

std::string TrackRayOptions::Check() const {
  if (min_rays_to_continue < 2) return "track_rays.min_rays_to_continue must be at least 2";
  if (min_rays_to_start < min_rays_to_continue)
    return "track_rays.min_rays_to_start must be at least min_rays_to_continue";
  return "";
}

namespace {

// Appends `piece` to `out` without its leading and trailing coasting frames, if it holds a point.
void Emit(Track piece, std::vector<Track>* out) {
  const auto first =
      std::find_if(piece.points.begin(), piece.points.end(), [](int p) { return p >= 0; });
  if (first == piece.points.end()) return;
  const auto last =
      std::find_if(piece.points.rbegin(), piece.points.rend(), [](int p) { return p >= 0; });
  piece.first_frame += static_cast<int>(first - piece.points.begin());
  piece.points = std::vector<int>(first, last.base());
  out->push_back(std::move(piece));
}

}  // namespace

std::vector<Track> ApplyTrackRayRules(const std::vector<Track>& tracks,
                                      const std::vector<std::vector<FramePoint>>& frames,
                                      const TrackRayOptions& options, TrackRaySummary* summary) {
  const std::string problem = options.Check();
  CheckArgument(problem.empty(), problem);
  std::vector<Track> out;
  TrackRaySummary s;
  for (const Track& track : tracks) {
    Track piece;
    bool started = false;
    int pieces = 0;
    for (int f = track.first_frame; f <= track.last_frame(); ++f) {
      const int p = track.PointAt(f);
      const int rays = p >= 0 ? frames[f][p].num_views() : 0;
      if (p >= 0 && started && rays < options.min_rays_to_continue) {
        Emit(std::move(piece), &out);
        piece = Track{};
        started = false;
      }
      if (p >= 0 && !started && rays >= options.min_rays_to_start) {
        started = true;
        ++pieces;
        piece.first_frame = f;
      }
      if (!started) {
        if (p >= 0) ++s.points_dropped;
        continue;
      }
      piece.points.push_back(p);
    }
    if (started) Emit(std::move(piece), &out);
    if (pieces == 0) ++s.tracks_dropped;
    if (pieces > 1) s.tracks_split += pieces - 1;
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Track& a, const Track& b) { return a.first_frame < b.first_frame; });
  if (summary) *summary = s;
  return out;
}

}  // namespace hamilton
