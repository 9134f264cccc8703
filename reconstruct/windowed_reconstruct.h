#pragma once
// Reconstruction of a take of any length in bounded memory (docs/streaming.md): the take is cut
// into windows of WindowOptions::window_s seconds, each read with WindowOptions::overlap_s
// seconds more on each side and run through Reconstruct() (reconstruct/reconstruct_session.h):
// reflection masks, correspondence, the bumped-camera check, tracking, labelling, swap repair,
// smoothing and gap filling all see the window and its overlaps. Only each window's core frames
// are kept and handed on in order, so memory holds one window, never the take.
//
// Stitching needs the same columns in every window: the marker set's (a skeleton with markers,
// unlabelled tracks dropped). A marker keeps its column across a boundary by construction; what
// the overlap buys is that tracking and labelling near a boundary see the frames beyond it, so
// that a window's core gets the labels and points the whole-take run gives (tests/reconstruct/
// windowed_reconstruct_test.cpp compares the two). Statistics over the take (reflection masks,
// the bump check's noise floors) are each window's own, except the static reflections: a first
// pass over the whole take finds them (core/reflection_mask.h StaticSpotGrid, bounded by the
// image), so the masks are the whole-take run's. A camera change found in a window's core is
// carried into every later window's rig.

#include <functional>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/rig.h"
#include "core/skeleton.h"
#include "core/trajectories.h"
#include "reconstruct/reconstruct_session.h"
#include "reconstruct/window_stitch.h"

namespace hamilton {

struct WindowOptions {
  // Core frames a window contributes, seconds; a take no longer than this is reconstructed whole
  // by ReconstructSession as before (every output byte the same).
  double window_s = 60.0;
  // Frames read before and after each core, seconds: more than tracking, labelling, smoothing and
  // filling need to look beyond a boundary (their windows are well under a second).
  double overlap_s = 2.0;
  // Empty when usable, else what is wrong.
  std::string Check() const;
  int WindowFrames(double rate_hz) const;
  int OverlapFrames(double rate_hz) const;
};

// Frames [first, first + count) of every rig camera (centroids[c] of rig camera c), asked for in
// increasing ranges; no later call asks for a frame before next_first (a range may overlap the
// one before from there on), so a source may hand the frames before it over instead of keeping
// them.
using CentroidRange =
    std::function<std::vector<CameraCentroids>(int first, int count, int next_first)>;
// Opens the take's centroids for one pass from its first frame (a take is read twice: once for
// the reflection masks, once to reconstruct).
using OpenCentroids = std::function<CentroidRange()>;
// Receives a window's core frames, in take order; chunk.first_frame is the take frame of its first
// sample.
using TrajectoryChunkSink = std::function<void(const MarkerTrajectories& chunk)>;

// Reconstructs a take of num_frames frames window by window. `skeleton` must hold markers and
// options.drop_unlabelled be true (std::invalid_argument otherwise). The summary counts each
// frame once, from the windows' cores: centroids, coverage, ghosts and the points and their means
// (FramePointCounts of the core frames); the reflections are the take's; a track (and a labelled
// one) is counted by the window whose core holds its first frame, so a track that crosses a
// boundary counts once (the per-frame and per-track lists themselves are left empty: they grow
// with the take); so are the track-ray rules' events, the swaps repaired and the gaps left, each
// by the window whose core holds its frame (a dropped point's, a repair's first, a gap's first).
// Labels, fills and camera changes are in take frames, stitched; labelling is the first window's;
// seconds and frames_per_second are the whole run's, reading included.
ReconstructSummary ReconstructWindowed(const Rig& rig, int num_frames, double rate_hz,
                                       const Skeleton& skeleton, const OpenCentroids& centroids,
                                       const TrajectoryChunkSink& sink,
                                       const ReconstructOptions& options = {},
                                       const WindowOptions& window = {},
                                       const ReconstructProgress& progress = {});

}  // namespace hamilton
