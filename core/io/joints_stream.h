#pragma once
// results/joints.csv written a chunk of frames at a time (docs/streaming.md): byte for byte what
// WriteJointsCsv (core/io/text_io.h) writes of the same poses, through a temporary file beside the
// target that Finish() renames over it (core/io/atomic_file.h).

#include <filesystem>
#include <string>
#include <vector>

#include "core/io/atomic_file.h"
#include "core/skeleton.h"

namespace hamilton {

// Appends frame `frame`'s rows to `buffer`: `frame,root,tx,ty,tz`, then `frame,joint,w,x,y,z` per
// segment. Throws std::invalid_argument when the pose has not one rotation per segment.
void AppendJointsCsvRows(const std::vector<std::string>& segments, const SkeletonPose& pose,
                         long long frame, std::string& buffer);

class JointsCsvStreamWriter {
 public:
  // `segments`: the segment names in skeleton order. Writes the header.
  JointsCsvStreamWriter(const std::filesystem::path& path, std::vector<std::string> segments);
  // Appends the poses as the next frames (numbered from 0 across every Append).
  void Append(const std::vector<SkeletonPose>& poses);
  // Renames the file over the target; std::runtime_error on a write error.
  void Finish();
  long long frames_written() const { return frames_; }

 private:
  AtomicFileStream file_;
  std::vector<std::string> segments_;
  std::string buffer_;
  long long frames_ = 0;
};

}  // namespace hamilton
