#pragma once
// Tracking over frames: links each frame's 3D points into tracks. Every active track predicts its
// next position with constant velocity; the frame's points are indexed in a FLANN k-d tree and each
// prediction looks up its nearest points; pairs within a gate are assigned one-to-one, nearest
// (relative to the gate) first, established tracks before newborn ones. A track that misses a few
// frames coasts on its prediction with a widening gate; past that it ends. Points left over start
// new tracks.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "reconstruct/correspondence.h"

namespace hamilton {

struct TrackingOptions {
  // Smallest gate around a prediction (metres): covers measurement noise and small accelerations.
  double min_gate_m = 0.012;
  // Largest plausible marker speed (m/s): the gate of a track's second point, when it has no
  // velocity yet.
  double max_speed_mps = 6.0;
  // Largest plausible acceleration (m/s^2): how fast a coasting track's gate widens.
  double max_accel_mps2 = 300.0;
  // Frames a track may miss before it ends.
  int max_coast_frames = 3;
  // Empty when the options are usable, else what is wrong.
  std::string Check() const;
};

// One track: the point it holds in each frame from first_frame on (-1 where it coasted).
struct Track {
  int first_frame = 0;
  std::vector<int> points;  // index into the frame's points, or -1
  int last_frame() const { return first_frame + static_cast<int>(points.size()) - 1; }
  bool Has(int frame) const {
    return frame >= first_frame && frame <= last_frame() && points[frame - first_frame] >= 0;
  }
  int PointAt(int frame) const { return Has(frame) ? points[frame - first_frame] : -1; }
  int NumObserved() const;
};

struct TrackingSummary {
  int tracks = 0;
  int tracks_longer_than_one_frame = 0;
  double mean_track_frames = 0.0;
};

// Links frames[f] (the points of frame f) into tracks; every point belongs to exactly one track.
// rate_hz converts the options' speeds to metres per frame. Tracks are ordered by first frame.
std::vector<Track> TrackPoints(const std::vector<std::vector<FramePoint>>& frames, double rate_hz,
                               const TrackingOptions& options = {},
                               TrackingSummary* summary = nullptr);

}  // namespace hamilton
