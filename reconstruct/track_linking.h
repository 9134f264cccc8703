#pragma once
// Linking of unlabelled tracks into trajectories, for takes without a marker set: a track that
// starts shortly after another ended, near where that one was heading, continues it. The result is
// fewer, longer unlabelled trajectories ("M001", ...). With a marker set, labelling does this job.

#include <string>
#include <vector>

#include "reconstruct/correspondence.h"
#include "reconstruct/tracking.h"

namespace hamilton {

struct TrackLinkingOptions {
  double max_gap_s = 0.25;       // longest break bridged, seconds
  double gate_m = 0.02;          // distance to the extrapolated position, at a one-frame break
  double gate_growth_mps = 1.0;  // the gate widens by this per second of break
  int min_track_frames = 3;      // shorter tracks are dropped (ghosts)
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// Groups tracks into trajectories: each inner list holds track indices in time order, without
// overlaps. Tracks shorter than min_track_frames appear in none.
std::vector<std::vector<int>> LinkTracks(const std::vector<std::vector<FramePoint>>& frames,
                                         const std::vector<Track>& tracks, double rate_hz,
                                         const TrackLinkingOptions& options = {});

}  // namespace hamilton
