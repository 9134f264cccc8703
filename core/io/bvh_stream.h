#pragma once
// A BVH motion written a chunk of frames at a time (docs/streaming.md), byte for byte what
// WriteBvh (core/io/bvh.h) writes of the whole motion. The MOTION section's "Frames:" line comes
// before the frames, so the frame lines go to a scratch file beside the target as they come;
// Finish() writes the hierarchy and the frame count into a temporary file, copies the frame lines
// after them and renames it over the target (core/io/atomic_file.h). A second copy of the frame
// lines on disk for a while, instead of a padded "Frames:" field, keeps the file what every BVH
// reader expects. An abandoned writer leaves the target as it was and removes both files.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/io/bvh.h"

namespace hamilton {

class BvhStreamWriter {
 public:
  // `shape`: the joints and frame time of the motion (its frames are ignored). Throws
  // std::invalid_argument as WriteBvh does for a motion it cannot write.
  BvhStreamWriter(const std::filesystem::path& path, const BvhMotion& shape, int precision = 6);
  // Appends the frames of `chunk` (the writer's joints) after those appended before.
  void Append(const BvhMotion& chunk);
  // Writes the file and renames it over the target; std::runtime_error on I/O failure.
  void Finish();
  long long frames_written() const { return frames_; }

 private:
  std::filesystem::path path_;
  BvhMotion shape_;  // joints and frame time; no frames
  int precision_;
  std::vector<std::pair<int, int>> order_;
  AtomicFileStream lines_;  // scratch: the frame lines, never renamed over anything
  std::vector<Eigen::Vector3d> previous_;
  std::string line_;
  long long frames_ = 0;
  bool finished_ = false;
};

}  // namespace hamilton
