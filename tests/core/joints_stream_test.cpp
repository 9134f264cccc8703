// JointsCsvStreamWriter: chunk by chunk, WriteJointsCsv's bytes; nothing at the target until
// Finish. JointsCsvStreamReader: chunk by chunk, ReadJointsCsv's poses; bad rows named by line.

#include "core/io/joints_stream.h"

#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/text_io.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

JointsTake RandomTake(int frames) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  JointsTake take;
  take.segments = {"pelvis", "thigh_l", "shank_l"};
  for (int f = 0; f < frames; ++f) {
    SkeletonPose pose;
    pose.root_translation = Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (size_t s = 0; s < take.segments.size(); ++s)
      pose.rotations.push_back(Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized());
    take.poses.push_back(pose);
  }
  return take;
}

TEST(JointsCsvStream, ChunksGiveWriteJointsCsvsBytes) {
  const JointsTake take = RandomTake(23);
  const fs::path dir = testing::TempDir();
  WriteJointsCsv(dir / "whole.csv", take);
  for (size_t chunk : {1, 5, 23}) {
    JointsCsvStreamWriter writer(dir / "streamed.csv", take.segments);
    for (size_t f = 0; f < take.poses.size(); f += chunk) {
      const size_t end = std::min(f + chunk, take.poses.size());
      writer.Append({take.poses.begin() + f, take.poses.begin() + end});
    }
    writer.Finish();
    EXPECT_EQ(writer.frames_written(), 23);
    EXPECT_EQ(testing::ReadText(dir / "streamed.csv"), testing::ReadText(dir / "whole.csv"))
        << "chunks of " << chunk;
  }
}

TEST(JointsCsvStream, NothingAtTheTargetBeforeFinish) {
  const fs::path dir = testing::TempDir();
  const JointsTake take = RandomTake(3);
  {
    JointsCsvStreamWriter abandoned(dir / "joints.csv", take.segments);
    abandoned.Append(take.poses);
  }
  EXPECT_TRUE(fs::is_empty(dir));
  JointsCsvStreamWriter writer(dir / "joints.csv", take.segments);
  writer.Append(take.poses);
  EXPECT_FALSE(fs::exists(dir / "joints.csv"));
  writer.Finish();
  EXPECT_EQ(ReadJointsCsv(dir / "joints.csv").poses.size(), 3u);
}

TEST(JointsCsvStream, RefusesAPoseOfOtherSegments) {
  JointsTake take = RandomTake(2);
  take.poses[1].rotations.pop_back();
  JointsCsvStreamWriter writer(testing::TempDir() / "joints.csv", take.segments);
  EXPECT_THROW(writer.Append(take.poses), std::invalid_argument);
}

void ExpectSamePoses(const std::vector<SkeletonPose>& a, const std::vector<SkeletonPose>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t f = 0; f < a.size(); ++f) {
    EXPECT_EQ(a[f].root_translation, b[f].root_translation) << f;
    ASSERT_EQ(a[f].rotations.size(), b[f].rotations.size());
    for (size_t s = 0; s < a[f].rotations.size(); ++s)
      EXPECT_EQ(a[f].rotations[s].coeffs(), b[f].rotations[s].coeffs()) << f << " " << s;
  }
}

TEST(JointsCsvStreamReader, ChunksGiveReadJointsCsvsPoses) {
  const fs::path path = testing::TempDir() / "joints.csv";
  WriteJointsCsv(path, RandomTake(23));
  const JointsTake whole = ReadJointsCsv(path);
  EXPECT_EQ(CountJointsCsvFrames(path), 23);
  for (int chunk : {1, 5, 23, 100}) {
    JointsCsvStreamReader reader(path);
    EXPECT_EQ(reader.segments(), whole.segments);
    std::vector<SkeletonPose> poses;
    for (std::vector<SkeletonPose> part; !(part = reader.Read(chunk)).empty();)
      poses.insert(poses.end(), part.begin(), part.end());
    ExpectSamePoses(poses, whole.poses);
  }
}

// A file whose line `line` (1-based) is replaced by `text`; the reader's error names `expected`.
void ExpectError(int line, const std::string& text, const std::string& expected) {
  const fs::path path = testing::TempDir() / "joints.csv";
  WriteJointsCsv(path, RandomTake(4));
  std::vector<std::string> lines;
  std::istringstream in(testing::ReadText(path));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  lines[line - 1] = text;
  std::string joined;
  for (const std::string& l : lines) joined += l + "\n";
  testing::WriteText(path, joined);
  try {
    JointsCsvStreamReader reader(path);
    while (!reader.Read(2).empty()) {
    }
    FAIL() << "no InputError for " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(JointsCsvStreamReader, NamesTheLineOfABadRow) {
  // Line 1 the header, then 4 lines a frame (root, pelvis, thigh_l, shank_l).
  ExpectError(1, "frame,joint,w,x,y", "line 1");
  ExpectError(7, "1,thigh_l,1,0,0", "line 7");
  ExpectError(8, "1,thigh_l,2,0,0,0", "line 8: the quaternion");
  ExpectError(10, "3,root,0,0,0", "line 10: frame 3 where frame 2 was expected");
  ExpectError(11, "2,knee,1,0,0,0", "line 11: joint 'knee' is not in frame 0");
  ExpectError(12, "", "frame 2: no rotation of joint 'thigh_l'");
  ExpectError(4, "0,pelvis,1,0,0,0", "line 4: a second rotation of 'pelvis' for frame 0");
}

}  // namespace
}  // namespace hamilton
