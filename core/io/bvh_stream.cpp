#include "core/io/bvh_stream.h"

#include <fstream>
#include <stdexcept>

#include "core/error.h"
#include "core/io/bvh_internal.h"

namespace hamilton {

namespace {

BvhMotion WithoutFrames(BvhMotion motion) {
  motion.rotations.clear();
  motion.translations.clear();
  return motion;
}

}  // namespace

BvhStreamWriter::BvhStreamWriter(const std::filesystem::path& path, const BvhMotion& shape,
                                 int precision)
    : path_(path),
      shape_(WithoutFrames(shape)),
      precision_(precision),
      lines_(path.string() + ".frames") {
  bvh_internal::CheckWritable(shape_, precision_);
  order_ = bvh_internal::DepthFirst(shape_.joints);
  previous_.resize(shape_.joints.size());
}

void BvhStreamWriter::Append(const BvhMotion& chunk) {
  CheckArgument(!finished_, "BvhStreamWriter: Append after Finish");
  CheckArgument(chunk.joints.size() == shape_.joints.size(),
                "BvhStreamWriter: the chunk's joints differ");
  bvh_internal::CheckWritable(chunk, precision_);
  for (int f = 0; f < chunk.num_frames(); ++f) {
    line_.clear();
    bvh_internal::AppendFrameLine(chunk, order_, f, frames_ == 0, precision_, previous_, line_);
    lines_.stream() << line_;
    ++frames_;
  }
}

void BvhStreamWriter::Finish() {
  CheckArgument(!finished_, "BvhStreamWriter: Finish twice");
  finished_ = true;
  std::fstream& scratch = lines_.stream();
  scratch.close();  // the scratch stream is write-only: read it back through its own stream
  if (scratch.fail()) throw std::runtime_error(path_.string() + ": write failed (disk full?)");
  std::ifstream lines(lines_.temporary_path(), std::ios::binary);
  AtomicFileStream file(path_);
  bvh_internal::WriteHierarchy(shape_, order_, precision_, file.stream());
  file.stream() << bvh_internal::MotionHeader(frames_, shape_.frame_time_s);
  if (frames_ > 0) file.stream() << lines.rdbuf();
  file.Commit();  // the scratch file goes with lines_
}

}  // namespace hamilton
