#include "synthetic/long_take.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "core/error.h"
#include "core/io/centroid_stream.h"
#include "core/io/text_io.h"
#include "synthetic/motion.h"

namespace hamilton {

namespace fs = std::filesystem;

std::string LongTakeOptions::Check() const {
  if (!(chunk_s > 0.0 && chunk_s <= 3600.0)) return "chunk_s must be in (0, 3600] seconds";
  return "";
}

namespace {

// The truth files that hold every frame of the take: not written for a long take.
void RemovePerFrameTruth(const SessionPaths& paths) {
  for (const char* name : {"markers.trc", "joints.csv", "visibility.csv"})
    fs::remove(paths.truth() / name);
  fs::remove_all(paths.truth() / "centroid_kinds");
}

uint64_t ChunkSeed(uint64_t seed, int chunk) {
  return chunk == 0 ? seed : seed ^ (0x9E3779B97F4A7C15ull * static_cast<uint64_t>(chunk));
}

}  // namespace

LongTakeSummary WriteLongSyntheticSession(const SyntheticSessionOptions& options,
                                          const fs::path& dir, const LongTakeOptions& long_take) {
  const std::string problem = long_take.Check();
  CheckArgument(problem.empty(), "LongTakeOptions: " + problem);
  CheckArgument(
      options.bvh_path.empty() && options.motion_start_s == 0.0 && options.capture.bumps.empty(),
      "WriteLongSyntheticSession: needs the walk from its start and no camera bumps");
  const int frames = options.NumFrames();
  const int chunk_frames = std::min(
      frames, std::max(1, static_cast<int>(std::lround(long_take.chunk_s * options.rate_hz))));
  SyntheticSessionOptions first = options;
  first.duration_s = chunk_frames / options.rate_hz;
  const SyntheticSession session = GenerateSyntheticSession(first);
  LongTakeSummary summary;
  summary.frames = frames;
  summary.first_chunk = WriteSyntheticSession(session, dir);

  const SessionPaths paths(dir);
  std::vector<std::unique_ptr<CentroidStreamWriter>> writers;
  for (const Camera& camera : session.rig.cameras)
    writers.push_back(std::make_unique<CentroidStreamWriter>(paths.capture_csv(camera.name)));
  for (int begin = 0; begin < frames; begin += chunk_frames, ++summary.chunks) {
    const int count = std::min(chunk_frames, frames - begin);
    CaptureTake chunk;
    if (begin == 0) {
      chunk = session.capture;
    } else {
      const std::vector<SkeletonPose> poses =
          GenerateWalkFrames(session.humanoid, options.walk, options.rate_hz, begin, count);
      chunk = GenerateCaptureTake(session.rig, session.humanoid, poses, options.capture,
                                  ChunkSeed(options.seed, summary.chunks));
    }
    for (size_t c = 0; c < writers.size(); ++c) writers[c]->Append(begin, chunk.centroids[c]);
    summary.centroids += chunk.NumCentroids();
  }
  for (auto& writer : writers) writer->Finish();
  for (const Camera& camera : session.rig.cameras)
    summary.capture_bytes += fs::file_size(paths.capture_csv(camera.name));
  SessionConfig config = session.config;
  config.frames = frames;
  WriteSessionToml(paths.session_toml(), config);
  RemovePerFrameTruth(paths);
  return summary;
}

}  // namespace hamilton
