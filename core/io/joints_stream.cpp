#include "core/io/joints_stream.h"

#include "core/error.h"
#include "core/io/csv.h"

namespace hamilton {

void AppendJointsCsvRows(const std::vector<std::string>& segments, const SkeletonPose& pose,
                         long long frame, std::string& buffer) {
  CheckArgument(pose.rotations.size() == segments.size(),
                "WriteJointsCsv: frame " + std::to_string(frame) + " has " +
                    std::to_string(pose.rotations.size()) + " rotations for " +
                    std::to_string(segments.size()) + " segments");
  csv::AppendInt(buffer, frame);
  buffer += ",root";
  for (int i = 0; i < 3; ++i) {
    buffer += ',';
    csv::AppendDouble(buffer, pose.root_translation[i]);
  }
  buffer += '\n';
  for (size_t s = 0; s < segments.size(); ++s) {
    const Eigen::Quaterniond& q = pose.rotations[s];
    csv::AppendInt(buffer, frame);
    buffer += ',';
    buffer += segments[s];
    for (double v : {q.w(), q.x(), q.y(), q.z()}) {
      buffer += ',';
      csv::AppendDouble(buffer, v);
    }
    buffer += '\n';
  }
}

JointsCsvStreamWriter::JointsCsvStreamWriter(const std::filesystem::path& path,
                                             std::vector<std::string> segments)
    : file_(path), segments_(std::move(segments)) {
  file_.stream() << "frame,joint,w,x,y,z\n";
}

void JointsCsvStreamWriter::Append(const std::vector<SkeletonPose>& poses) {
  buffer_.clear();
  for (const SkeletonPose& pose : poses) AppendJointsCsvRows(segments_, pose, frames_++, buffer_);
  file_.stream() << buffer_;
}

void JointsCsvStreamWriter::Finish() { file_.Commit(); }

}  // namespace hamilton
