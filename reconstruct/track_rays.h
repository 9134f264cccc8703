#pragma once
// Rays needed to start and to continue a track, as Motive's "minimum rays to start" and "to
// continue" (its defaults 3 and 2): a track begins only at a point that at least
// min_rays_to_start cameras see, and ends at a point that fewer than min_rays_to_continue see (the
// track may begin again later at a point that satisfies the start rule). A chance crossing of two
// stray rays (a ghost) can then never begin a track, while a marker that dips to two cameras keeps
// its track. A real-time system must discard the points before a track's start; offline
// reconstruction need not: with keep_history_before_start, a track that reaches the start rule
// keeps the frames before that point too (a marker that comes back into view of two cameras, then
// three, is kept from its first frame). Points of dropped stretches belong to no track any more.

#include <string>
#include <vector>

#include "reconstruct/correspondence.h"
#include "reconstruct/tracking.h"

namespace hamilton {

struct TrackRayOptions {
  int min_rays_to_start = 3;
  int min_rays_to_continue = 2;
  bool keep_history_before_start = true;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

struct TrackRaySummary {
  long points_dropped = 0;  // points that left every track
  int tracks_dropped = 0;   // tracks with no point that may start one
  int tracks_split = 0;     // tracks ended by the continue rule and begun again
  // The frame of each of those events (a dropped point's, a dropped track's first, the first of
  // a piece begun again), so that a window counts only the events in its core.
  std::vector<int> dropped_point_frames, dropped_track_frames, split_frames;
};

// The tracks after the rules, ordered by first frame. frames[f] are the points the tracks refer
// to. Throws std::invalid_argument on invalid options.
std::vector<Track> ApplyTrackRayRules(const std::vector<Track>& tracks,
                                      const std::vector<std::vector<FramePoint>>& frames,
                                      const TrackRayOptions& options,
                                      TrackRaySummary* summary = nullptr);

}  // namespace hamilton
