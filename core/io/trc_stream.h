#pragma once
// A TRC file written a chunk of frames at a time (docs/streaming.md), byte for byte what WriteTrc
// writes except for the frame count: NumFrames and OrigNumFrames are written as a field of
// kTrcFrameCountWidth characters (the count, then blanks), patched in place by Finish(). Readers
// split the header's values on runs of blanks and tabs (OpenSim's TRCFileAdapter and ours), so
// the blanks are harmless. Written through a temporary file renamed over the target by Finish()
// (core/io/atomic_file.h).

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/trc.h"
#include "core/trajectories.h"

namespace hamilton {

inline constexpr int kTrcFrameCountWidth = 10;

class TrcStreamWriter {
 public:
  // Markers `labels` at rate_hz, the first frame written is Hamilton's 0-based first_frame. Throws
  // std::invalid_argument for labels or a rate WriteTrc would refuse.
  TrcStreamWriter(const std::filesystem::path& path, const std::vector<std::string>& labels,
                  double rate_hz, int first_frame, const TrcWriteOptions& options = {});
  // Appends the rows of `chunk` (its labels must be the writer's; its frames follow the last).
  void Append(const MarkerTrajectories& chunk);
  // Patches the frame count and renames the file over the target.
  void Finish();
  int frames_written() const { return frames_; }

 private:
  AtomicFileStream file_;
  MarkerTrajectories shape_;  // labels, rate and first frame; no samples
  TrcWriteOptions options_;
  std::string header_;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace hamilton
