// results/joints.csv: joint rotations per frame, header `frame,joint,w,x,y,z`, plus one
// `frame,root,tx,ty,tz` row per frame with the root translation (docs/formats.md).

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"
#include "core/io/joints_stream.h"
#include "core/io/text_io.h"

namespace hamilton {

namespace {

struct FrameRows {
  bool has_translation = false;
  std::vector<bool> has_rotation;
  SkeletonPose pose;
};

}  // namespace

JointsTake ReadJointsCsv(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string text = ReadFileToString(path);
  csv::CsvReader reader(file, text);
  reader.ReadHeader({"frame", "joint", "w", "x", "y", "z"});
  // Every frame has a root row, so a valid file has fewer frames than lines: a bound that keeps a
  // corrupt frame number from allocating gigabytes.
  const long long max_frame = std::count(text.begin(), text.end(), '\n');
  JointsTake take;
  std::unordered_map<std::string, int> segment_index;  // by name, in order of first appearance
  std::vector<FrameRows> frames;
  while (reader.Next()) {
    const JointsCsvRow row = ParseJointsCsvRow(reader, max_frame);
    const long long frame = row.frame;
    if (static_cast<size_t>(frame) >= frames.size()) frames.resize(frame + 1);
    FrameRows& rows = frames[frame];
    if (row.root) {
      if (rows.has_translation)
        reader.Fail("a second root translation for frame " + std::to_string(frame));
      rows.has_translation = true;
      rows.pose.root_translation = row.translation;
      continue;
    }
    const std::string& name = row.joint;
    auto [it, inserted] = segment_index.emplace(name, static_cast<int>(take.segments.size()));
    if (inserted) take.segments.push_back(name);
    const int index = it->second;
    if (rows.has_rotation.size() <= static_cast<size_t>(index)) {
      rows.has_rotation.resize(index + 1, false);
      rows.pose.rotations.resize(index + 1, Eigen::Quaterniond::Identity());
    }
    if (rows.has_rotation[index])
      reader.Fail("a second rotation of '" + name + "' for frame " + std::to_string(frame));
    rows.has_rotation[index] = true;
    rows.pose.rotations[index] = row.rotation;
  }
  const size_t num_segments = take.segments.size();
  take.poses.reserve(frames.size());
  for (size_t frame = 0; frame < frames.size(); ++frame) {
    FrameRows& rows = frames[frame];
    const std::string where = "frame " + std::to_string(frame);
    if (!rows.has_translation)
      throw InputError(file, where, "no 'frame,root,tx,ty,tz' row (every frame needs one)");
    rows.has_rotation.resize(num_segments, false);
    for (size_t s = 0; s < num_segments; ++s)
      if (!rows.has_rotation[s])
        throw InputError(file, where, "no rotation of joint '" + take.segments[s] + "'");
    rows.pose.rotations.resize(num_segments);
    take.poses.push_back(std::move(rows.pose));
  }
  return take;
}

void WriteJointsCsv(const std::filesystem::path& path, const JointsTake& take) {
  std::string buffer = "frame,joint,w,x,y,z\n";
  for (size_t frame = 0; frame < take.poses.size(); ++frame)
    AppendJointsCsvRows(take.segments, take.poses[frame], static_cast<long long>(frame), buffer);
  WriteFileAtomically(path, [&](std::ostream& out) { out << buffer; });
}

}  // namespace hamilton
