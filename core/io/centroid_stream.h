#pragma once
// capture/<camera>.csv (header `frame,x,y,radius`, rows sorted by frame; docs/formats.md) a range
// of frames at a time, for takes too long to hold (an hour at 240 Hz of 8 cameras and 45 markers
// is about 3 GB of centroid files). See docs/streaming.md.

#include <deque>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "core/centroids.h"
#include "core/io/atomic_file.h"

namespace hamilton {

// Reads frames in increasing ranges; the frames of the last range are kept so that the next range
// may overlap it (a windowed reconstruction reads its windows' overlaps twice). The checks are
// ReadCentroidCsv's, plus one: a row whose frame is below the row before it is an InputError
// naming its line (the format's rows come sorted by frame).
class CentroidStreamReader {
 public:
  // num_frames: frames of the take (rows past it are an InputError); 0: as many as the file holds.
  // The file is read block_bytes at a time. Throws InputError when the file cannot be opened or
  // its header is wrong.
  CentroidStreamReader(const std::filesystem::path& path, int num_frames,
                       size_t block_bytes = size_t{1} << 20);
  // Frames [first_frame, first_frame + count) (frames without rows are empty). first_frame must not
  // be below an earlier call's keep_from: the frames before keep_from are handed over (moved out),
  // the others copied and kept for the next call. keep_from -1: first_frame (all kept).
  CameraCentroids Read(int first_frame, int count, int keep_from = -1);
  // 1 + the largest frame with a row read so far (the file's frame count once at_end()).
  int frames_seen() const { return last_frame_ + 1; }
  bool at_end() const { return eof_ && pending_.empty(); }
  // Reads the rest of the file (keeping only frames from `keep_from` on) to learn frames_seen().
  void ReadToEnd(int keep_from);

 private:
  void ReadBlock();               // parses the next block of whole lines into buffer_
  void Forget(int before_frame);  // drops the frames before before_frame

  std::string path_;
  std::ifstream in_;
  int num_frames_ = 0;
  size_t block_bytes_ = 0;
  size_t columns_ = 0;  // 3 or 4 (the radius column may be absent)
  int lines_before_ = 0;
  std::string pending_;  // the start of a line cut by the last block
  bool eof_ = false;
  std::deque<std::vector<Centroid>> buffer_;  // frames buffer_first_, buffer_first_ + 1, ...
  int buffer_first_ = 0;
  int last_frame_ = -1;
};

// Appends the rows of frames first_frame, first_frame + 1, ... of `centroids` to `buffer`,
// flushing it to `out` whenever it passes 1 MB.
void AppendCentroidRows(int first_frame, const CameraCentroids& centroids, std::string* buffer,
                        std::ostream& out);

// Writes a centroid file chunk by chunk, through a temporary file that Finish() renames over the
// target (core/io/atomic_file.h); the bytes are WriteCentroidCsv's for the same frames.
class CentroidStreamWriter {
 public:
  explicit CentroidStreamWriter(const std::filesystem::path& path);
  // Appends frames first_frame, first_frame + 1, ...; first_frame must not go back.
  void Append(int first_frame, const CameraCentroids& centroids);
  void Finish();

 private:
  AtomicFileStream file_;
  std::string buffer_;
  int next_frame_ = 0;
};

}  // namespace hamilton
