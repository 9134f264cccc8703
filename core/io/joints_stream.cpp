#include "core/io/joints_stream.h"

#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/io/csv.h"
#include "core/io/csv_blocks.h"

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

JointsCsvRow ParseJointsCsvRow(const csv::CsvReader& reader, long long max_frame) {
  if (reader.size() != 5 && reader.size() != 6)
    reader.Fail("expected 6 fields (frame,joint,w,x,y,z) or 5 (frame,root,tx,ty,tz), got " +
                std::to_string(reader.size()));
  JointsCsvRow row;
  row.line = reader.line();
  row.frame = reader.Int(0, "frame", 0, max_frame);
  if (reader.size() == 5) {
    if (reader.field(1) != "root") reader.Fail("a 5-field row must be 'frame,root,tx,ty,tz'");
    row.root = true;
    row.translation = {reader.Double(2, "tx"), reader.Double(3, "ty"), reader.Double(4, "tz")};
    return row;
  }
  row.joint = std::string(reader.field(1));
  if (row.joint.empty()) reader.Fail("the joint name is empty");
  row.rotation = Eigen::Quaterniond(reader.Double(2, "w"), reader.Double(3, "x"),
                                    reader.Double(4, "y"), reader.Double(5, "z"));
  const double norm = row.rotation.norm();
  if (std::abs(norm - 1.0) > 1e-3)
    reader.Fail("the quaternion (w,x,y,z) must be a unit quaternion, its norm is " +
                std::to_string(norm));
  if (std::abs(norm - 1.0) > 1e-12) row.rotation.normalize();
  return row;
}

JointsCsvStreamReader::JointsCsvStreamReader(const std::filesystem::path& path)
    : file_(path.string()), reader_(std::make_unique<csv::CsvBlockReader>(path)) {
  if (!reader_->Next()) throw InputError(file_, "line 1", "no header");
  const csv::CsvReader& header = reader_->row();
  // ReadHeader reads the next line of its own text: check the fields of this one instead.
  const std::vector<std::string_view> expected = {"frame", "joint", "w", "x", "y", "z"};
  bool ok = header.size() == expected.size();
  for (size_t i = 0; ok && i < expected.size(); ++i) ok = header.field(i) == expected[i];
  if (!ok) header.Fail("the header must be frame,joint,w,x,y,z");
  have_row_ = NextRow();
  has_first_ = ReadFrame(&first_);  // frame 0 names the segments
}

JointsCsvStreamReader::~JointsCsvStreamReader() = default;

bool JointsCsvStreamReader::NextRow() {
  if (!reader_->Next()) return false;
  row_ = ParseJointsCsvRow(reader_->row(), std::numeric_limits<int>::max());
  return true;
}

bool JointsCsvStreamReader::ReadFrame(SkeletonPose* pose) {
  if (!have_row_) return false;
  const long long frame = row_.frame;
  const auto line = [this] { return "line " + std::to_string(row_.line); };
  if (frame != next_frame_)
    throw InputError(file_, line(),
                     "frame " + std::to_string(frame) + " where frame " +
                         std::to_string(next_frame_) +
                         " was expected: the report reads joints.csv frame by frame, in order, "
                         "as Hamilton writes it");
  pose->rotations.assign(segments_.size(), Eigen::Quaterniond::Identity());
  std::vector<bool> seen(segments_.size(), false);
  bool has_translation = false;
  for (; have_row_ && row_.frame == frame; have_row_ = NextRow()) {
    if (row_.root) {
      if (has_translation)
        throw InputError(file_, line(),
                         "a second root translation for frame " + std::to_string(frame));
      has_translation = true;
      pose->root_translation = row_.translation;
      continue;
    }
    if (frame == 0 &&
        segment_index_.emplace(row_.joint, static_cast<int>(segments_.size())).second) {
      segments_.push_back(row_.joint);
      pose->rotations.push_back(Eigen::Quaterniond::Identity());
      seen.push_back(false);
    }
    const auto it = segment_index_.find(row_.joint);
    if (it == segment_index_.end())
      throw InputError(file_, line(), "joint '" + row_.joint + "' is not in frame 0");
    if (seen[it->second])
      throw InputError(
          file_, line(),
          "a second rotation of '" + row_.joint + "' for frame " + std::to_string(frame));
    seen[it->second] = true;
    pose->rotations[it->second] = row_.rotation;
  }
  const std::string at = "frame " + std::to_string(frame);
  if (!has_translation)
    throw InputError(file_, at, "no 'frame,root,tx,ty,tz' row (every frame needs one)");
  for (size_t s = 0; s < segments_.size(); ++s)
    if (!seen[s]) throw InputError(file_, at, "no rotation of joint '" + segments_[s] + "'");
  ++next_frame_;
  return true;
}

std::vector<SkeletonPose> JointsCsvStreamReader::Read(int max_frames) {
  std::vector<SkeletonPose> poses;
  if (has_first_ && max_frames > 0) poses.push_back(std::move(first_)), has_first_ = false;
  SkeletonPose pose;
  while (static_cast<int>(poses.size()) < max_frames && ReadFrame(&pose)) poses.push_back(pose);
  return poses;
}

long long CountJointsCsvFrames(const std::filesystem::path& path) {
  csv::CsvBlockReader reader(path);
  long long frames = 0;
  while (reader.Next()) frames += reader.row().size() == 5 && reader.row().field(1) == "root";
  return frames;
}

}  // namespace hamilton
