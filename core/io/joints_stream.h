#pragma once
// results/joints.csv written a chunk of frames at a time (docs/streaming.md): byte for byte what
// WriteJointsCsv (core/io/text_io.h) writes of the same poses, through a temporary file beside the
// target that Finish() renames over it (core/io/atomic_file.h). And read a chunk of frames at a
// time: the poses ReadJointsCsv reads of the same file.

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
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

namespace csv {
class CsvReader;
class CsvBlockReader;
}  // namespace csv

// One row of joints.csv, checked: `frame,root,tx,ty,tz` or `frame,joint,w,x,y,z` with a unit
// quaternion (renormalised). Throws InputError naming the file's line.
struct JointsCsvRow {
  long long frame = 0;
  bool root = false;
  std::string joint;            // empty for a root row
  Eigen::Vector3d translation;  // root rows, metres
  Eigen::Quaterniond rotation;  // joint rows
  int line = 0;                 // 1-based line of the file
};
JointsCsvRow ParseJointsCsvRow(const csv::CsvReader& reader, long long max_frame);

// Reads joints.csv a chunk of frames at a time. The rows of a frame must come together and the
// frames in order from 0, as Hamilton writes them (ReadJointsCsv also takes them in any order);
// the segments are those of frame 0, in the order of its rows.
class JointsCsvStreamReader {
 public:
  // Reads the header and frame 0. Throws InputError naming the file and the line.
  explicit JointsCsvStreamReader(const std::filesystem::path& path);
  ~JointsCsvStreamReader();
  JointsCsvStreamReader(const JointsCsvStreamReader&) = delete;
  JointsCsvStreamReader& operator=(const JointsCsvStreamReader&) = delete;

  const std::vector<std::string>& segments() const { return segments_; }
  // The next min(max_frames, frames left) poses (rotations in segments() order); empty at the
  // end of the file.
  std::vector<SkeletonPose> Read(int max_frames);

 private:
  bool NextRow();                      // the next row into row_; false at the end
  bool ReadFrame(SkeletonPose* pose);  // the frame whose first row is row_

  std::string file_;
  std::unique_ptr<csv::CsvBlockReader> reader_;
  std::vector<std::string> segments_;
  std::unordered_map<std::string, int> segment_index_;
  JointsCsvRow row_;
  bool have_row_ = false;
  long long next_frame_ = 0;
  SkeletonPose first_;  // frame 0, read by the constructor
  bool has_first_ = false;
};

// The frames of a joints.csv (its root rows), counted a block at a time.
long long CountJointsCsvFrames(const std::filesystem::path& path);

}  // namespace hamilton
