#pragma once
// Synthetic sessions with a capture take too long to hold (an hour at 240 Hz of 8 cameras and 45
// markers is about 3 GB of centroid files): written a chunk at a time (docs/streaming.md).

#include <cstdint>
#include <filesystem>
#include <string>

#include "synthetic/synthetic_session.h"

namespace hamilton {

struct LongTakeOptions {
  double chunk_s = 60.0;  // seconds of the take generated and written at a time
  // Empty when usable, else what is wrong.
  std::string Check() const;
};

struct LongTakeSummary {
  int frames = 0;  // of the capture take
  int chunks = 0;
  size_t centroids = 0;  // rows of capture/*.csv
  uintmax_t capture_bytes = 0;
  SyntheticWriteSummary first_chunk;  // the session of the first chunk, as first written
};

// Writes the session of `options` (options.duration_s long) into `dir` without holding its
// capture take: first the session of its first chunk exactly as WriteSyntheticSession writes it
// (calibration, static take, subject, truth/rig.toml, truth/skeleton.toml, truth/bumps.toml), then
// capture/<camera>.csv again chunk by chunk (core/io/centroid_stream.h): chunk k holds the walk's
// frames [k, k + 1) * chunk (GenerateWalkFrames) through GenerateCaptureTake, chunk 0 with
// options.seed (so it is the first chunk's session's own capture), chunk k with a seed derived
// from it. The capture's random conditions (dropouts, noise, ghosts, reflections) are drawn per
// chunk, so static reflections move at chunk boundaries. session.toml gets the whole take's
// frames. The per-frame truth of the take (truth/markers.trc, joints.csv, visibility.csv,
// centroid_kinds/) is not written: `hamilton evaluate` does not apply to a long take.
// Needs the procedural walk from its start (no BVH motion, motion_start_s 0) and no camera bumps:
// std::invalid_argument otherwise.
LongTakeSummary WriteLongSyntheticSession(const SyntheticSessionOptions& options,
                                          const std::filesystem::path& dir,
                                          const LongTakeOptions& long_take = {});

}  // namespace hamilton
