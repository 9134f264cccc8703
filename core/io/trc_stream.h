#pragma once
// A TRC file written a chunk of frames at a time (docs/streaming.md), byte for byte what WriteTrc
// writes except for the frame count: NumFrames and OrigNumFrames are written as a field of
// kTrcFrameCountWidth characters (the count, then blanks), patched in place by Finish(). Readers
// split the header's values on runs of blanks and tabs (OpenSim's TRCFileAdapter and ours), so
// the blanks are harmless. Written through a temporary file renamed over the target by Finish()
// (core/io/atomic_file.h).
//
// TrcStreamReader reads a TRC file's header, then its rows a chunk at a time: the chunks, one after
// the other, hold what ReadTrc reads of the whole file (same labels, samples, first_frame, and the
// same InputError naming the line for a bad row).

#include <filesystem>
#include <fstream>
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

class TrcStreamReader {
 public:
  // Reads the five header lines; throws InputError(file, "line N", ...) as ReadTrc does.
  explicit TrcStreamReader(const std::filesystem::path& path);
  const std::vector<std::string>& labels() const { return labels_; }
  double rate_hz() const { return rate_hz_; }
  int frames_read() const { return frames_read_; }
  // The next min(max_frames, rows left) rows, in metres (residual 0, camera mask 0), first_frame
  // set to their 0-based frame number (the first row's frame number - 1, then consecutive, as
  // ReadTrc numbers them); num_frames 0 at the end of the file.
  MarkerTrajectories Read(int max_frames);

 private:
  bool NextLine(std::string* line);

  std::string file_;
  std::ifstream in_;
  std::vector<std::string> labels_;
  double rate_hz_ = 0.0;
  double scale_to_m_ = 1e-3;
  size_t next_line_ = 0;  // 0-based index of the next line NextLine returns
  std::string pending_;   // a data line read with the header (line 5 when it is data)
  bool has_pending_ = false;
  int first_frame_ = 0;
  int frames_read_ = 0;
};

}  // namespace hamilton
