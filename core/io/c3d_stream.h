#pragma once
// C3D files a chunk of frames at a time, for takes too long to hold (an hour at 240 Hz of 45
// markers is about 0.6 GB of C3D; its MarkerTrajectories three times that). See
// docs/streaming.md.
//
// C3dStreamWriter writes the header and the parameters first, for a frame count patched at the
// end, then the frames as they come, into a temporary file beside the target that Finish() renames
// over it (core/io/atomic_file.h): an abandoned writer leaves the target as it was. The frame count
// is always stored in TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD and POINT:FRAMES (a float) as
// well as in the header, so that the parameter section does not change size when it is patched;
// readers take the header's count when it fits 16 bits (ours and every reader that follows the C3D
// standard). The file is otherwise what WriteC3dTrajectories writes: Intel, float storage,
// millimetres. One difference: POINT:SCALE, which sets the residuals' resolution, is chosen before
// the first frame (C3dStreamOptions) instead of from the largest residual of the take; larger
// residuals saturate at 255 steps.
//
// C3dStreamReader reads the header and parameters, then frames in chunks of a size the caller
// chooses, as MarkerTrajectories in metres (C3dToTrajectories of each chunk).

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/c3d.h"
#include "core/trajectories.h"

namespace hamilton {

struct C3dStreamOptions {
  // |POINT:SCALE|: millimetres a residual step (residuals are stored in 255 steps of it).
  double residual_step_mm = 0.01;
  // Empty when usable, else what is wrong.
  std::string Check() const;
};

class C3dStreamWriter {
 public:
  // Points `labels` (fixed for the file), at rate_hz; first_frame is Hamilton's 0-based frame
  // number of the first frame written. Throws std::invalid_argument for bad arguments,
  // std::runtime_error when the temporary file cannot be opened.
  C3dStreamWriter(const std::filesystem::path& path, const std::vector<std::string>& labels,
                  double rate_hz, int first_frame, const C3dStreamOptions& options = {});
  // Appends every frame of `chunk` (its labels must be the writer's; its first_frame is ignored:
  // frames follow each other).
  void Append(const MarkerTrajectories& chunk);
  // Patches the frame count into the header and parameters, pads the last block and renames the
  // file over the target. Throws std::runtime_error on I/O failure.
  void Finish();
  int frames_written() const { return frames_; }

 private:
  std::filesystem::path path_;
  AtomicFileStream file_;
  std::vector<std::string> labels_;
  C3dFile meta_;  // header fields and parameters, no samples
  size_t header_bytes_ = 0;
  int frames_ = 0;
  bool finished_ = false;
};

// C3dCountedWriter writes, a chunk of frames at a time, the very bytes WriteC3d writes of a
// points-only file whose frame count and POINT:SCALE are known before its first frame: a take's
// second pass, after a first pass counted its frames and found its largest residual (solved.c3d of
// solve/solve_lab_file.h). Through a temporary file beside the target, as C3dStreamWriter.
class C3dCountedWriter {
 public:
  // `metadata`: the file without samples (num_frames, num_points, scale and parameters set, e.g.
  // by C3dMetadataFromTrajectories; no analog channels, no trailing data). Throws
  // std::invalid_argument for such a file, std::runtime_error when the file cannot be opened.
  C3dCountedWriter(const std::filesystem::path& path, C3dFile metadata);
  // Appends every frame of `chunk` (its labels the file's POINT:LABELS), its residuals in the
  // file's POINT:SCALE. Throws std::invalid_argument past the file's frame count.
  void Append(const MarkerTrajectories& chunk);
  // Pads the last block and renames the file over the target. Throws std::invalid_argument when
  // fewer frames than the count were appended, std::runtime_error on I/O failure.
  void Finish();
  int frames_written() const { return frames_; }

 private:
  AtomicFileStream file_;
  C3dFile meta_;
  std::vector<std::string> labels_;
  int frames_ = 0;
};

class C3dStreamReader {
 public:
  // Reads the header and parameters; throws InputError naming the file and the byte on bad input.
  explicit C3dStreamReader(const std::filesystem::path& path);
  // The file's header fields and parameters (num_frames and num_points set; no samples).
  const C3dFile& metadata() const { return meta_; }
  int num_frames() const { return meta_.num_frames; }
  int frames_read() const { return next_frame_; }
  // The next min(max_frames, frames left) frames, in metres, first_frame set to their 0-based
  // frame number; num_frames 0 at the end of the file.
  MarkerTrajectories Read(int max_frames);

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  C3dFile meta_;
  size_t data_offset_ = 0;  // byte offset of the first frame
  size_t frame_bytes_ = 0;
  bool unsigned_analog_ = false;
  int next_frame_ = 0;
};

}  // namespace hamilton
