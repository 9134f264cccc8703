// JointsCsvStreamWriter: chunk by chunk, WriteJointsCsv's bytes; nothing at the target until
// Finish.

#include "core/io/joints_stream.h"

#include <random>

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hamilton
