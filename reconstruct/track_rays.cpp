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

namespace {

// The pieces of `track` between points with fewer than min_rays_to_continue rays (those points
// dropped), each with the index of its first point that may start a track (-1: none).
struct Piece {
  Track track;
  int start = -1;  // frame of the first point with enough rays to start
  int points = 0;
};

std::vector<Piece> SplitAtBreaks(const Track& track,
                                 const std::vector<std::vector<FramePoint>>& frames,
                                 const TrackRayOptions& options, std::vector<int>* dropped) {
  std::vector<Piece> pieces(1);
  pieces.back().track.first_frame = track.first_frame;
  for (int f = track.first_frame; f <= track.last_frame(); ++f) {
    const int p = track.PointAt(f);
    const int rays = p >= 0 ? frames[f][p].num_views() : 0;
    if (p >= 0 && rays < options.min_rays_to_continue) {
      dropped->push_back(f);
      pieces.emplace_back().track.first_frame = f + 1;
      continue;
    }
    Piece& piece = pieces.back();
    piece.track.points.push_back(p);
    if (p < 0) continue;
    ++piece.points;
    if (piece.start < 0 && rays >= options.min_rays_to_start) piece.start = f;
  }
  return pieces;
}

// Appends the frames of `track`'s points before frame `end`.
void AddPointFrames(const Track& track, int end, std::vector<int>* frames) {
  for (int f = track.first_frame; f < end; ++f)
    if (track.PointAt(f) >= 0) frames->push_back(f);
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
    int started = 0;
    for (Piece& piece : SplitAtBreaks(track, frames, options, &s.dropped_point_frames)) {
      if (piece.start < 0) {
        AddPointFrames(piece.track, piece.track.last_frame() + 1, &s.dropped_point_frames);
        continue;
      }
      if (++started > 1) s.split_frames.push_back(piece.track.first_frame);
      if (!options.keep_history_before_start) {
        AddPointFrames(piece.track, piece.start, &s.dropped_point_frames);
        const int skip = piece.start - piece.track.first_frame;
        piece.track.points.erase(piece.track.points.begin(), piece.track.points.begin() + skip);
        piece.track.first_frame = piece.start;
      }
      Emit(std::move(piece.track), &out);
    }
    if (started == 0) s.dropped_track_frames.push_back(track.first_frame);
  }
  s.points_dropped = static_cast<long>(s.dropped_point_frames.size());
  s.tracks_dropped = static_cast<int>(s.dropped_track_frames.size());
  s.tracks_split = static_cast<int>(s.split_frames.size());
  std::stable_sort(out.begin(), out.end(),
                   [](const Track& a, const Track& b) { return a.first_frame < b.first_frame; });
  if (summary) *summary = s;
  return out;
}

}  // namespace hamilton
