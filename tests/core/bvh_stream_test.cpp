// BvhStreamWriter: chunk by chunk, WriteBvh's bytes (the Euler angles kept continuous across chunk
// boundaries, the exact frame count); nothing at the target, and no scratch file, until Finish.

#include "core/io/bvh_stream.h"

#include <numbers>

#include <gtest/gtest.h>

#include "core/io/bvh.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// A root (position and ZYX rotation channels) and a child turning about Z by 10 degrees a frame
// for 60 frames: 600 degrees, so the angles unwrap past 180 across chunk boundaries.
BvhMotion Spin(int frames) {
  BvhMotion motion;
  motion.frame_time_s = 1.0 / 120.0;
  BvhJoint root{"Hips",
                -1,
                Eigen::Vector3d::Zero(),
                {BvhChannel::kXposition, BvhChannel::kYposition, BvhChannel::kZposition,
                 BvhChannel::kZrotation, BvhChannel::kYrotation, BvhChannel::kXrotation}};
  BvhJoint child{"Spine",
                 0,
                 Eigen::Vector3d(0, 10, 0),
                 {BvhChannel::kZrotation, BvhChannel::kYrotation, BvhChannel::kXrotation}};
  BvhJoint end{"Spine_End", 1, Eigen::Vector3d(0, 5, 0), {}, true};
  motion.joints = {root, child, end};
  for (int f = 0; f < frames; ++f) {
    const double a = f * 10.0 * std::numbers::pi / 180.0;
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(0.01 * f, Eigen::Vector3d::UnitY()));
    motion.rotations.push_back({turn, turn.conjugate(), Eigen::Quaterniond::Identity()});
    motion.translations.push_back(
        {Eigen::Vector3d(f, 90, -0.5 * f), motion.joints[1].offset, motion.joints[2].offset});
  }
  return motion;
}

BvhMotion Frames(const BvhMotion& motion, int first, int count) {
  BvhMotion part = motion;
  part.rotations.assign(motion.rotations.begin() + first, motion.rotations.begin() + first + count);
  part.translations.assign(motion.translations.begin() + first,
                           motion.translations.begin() + first + count);
  return part;
}

TEST(BvhStream, ChunksGiveWriteBvhsBytes) {
  const BvhMotion motion = Spin(60);
  const fs::path dir = testing::TempDir();
  WriteBvh(dir / "whole.bvh", motion);
  for (int chunk : {1, 7, 60}) {
    BvhStreamWriter writer(dir / "streamed.bvh", motion);
    for (int f = 0; f < motion.num_frames(); f += chunk)
      writer.Append(Frames(motion, f, std::min(chunk, motion.num_frames() - f)));
    writer.Finish();
    EXPECT_EQ(writer.frames_written(), 60);
    EXPECT_EQ(testing::ReadText(dir / "streamed.bvh"), testing::ReadText(dir / "whole.bvh"))
        << "chunks of " << chunk;
  }
  // The continuity the chunks had to carry: the root's Z angle goes on past 180 degrees.
  EXPECT_EQ(ReadBvh(dir / "streamed.bvh").num_frames(), 60);
  EXPECT_NE(testing::ReadText(dir / "whole.bvh").find(" 590.000000 "), std::string::npos);
}

TEST(BvhStream, NoFramesGiveWriteBvhsBytes) {
  const BvhMotion motion = Frames(Spin(1), 0, 0);
  const fs::path dir = testing::TempDir();
  WriteBvh(dir / "whole.bvh", motion);
  BvhStreamWriter writer(dir / "streamed.bvh", motion);
  writer.Finish();
  EXPECT_EQ(testing::ReadText(dir / "streamed.bvh"), testing::ReadText(dir / "whole.bvh"));
}

TEST(BvhStream, NothingAtTheTargetBeforeFinishAndNoScratchAfter) {
  const fs::path dir = testing::TempDir();
  const BvhMotion motion = Spin(5);
  {
    BvhStreamWriter abandoned(dir / "motion.bvh", motion);
    abandoned.Append(motion);
  }
  EXPECT_TRUE(fs::is_empty(dir));
  {
    BvhStreamWriter writer(dir / "motion.bvh", motion);
    writer.Append(motion);
    EXPECT_FALSE(fs::exists(dir / "motion.bvh"));
    writer.Finish();
  }
  EXPECT_EQ(ReadBvh(dir / "motion.bvh").num_frames(), 5);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST(BvhStream, RefusesAChunkOfOtherJoints) {
  const BvhMotion motion = Spin(3);
  BvhStreamWriter writer(testing::TempDir() / "motion.bvh", motion);
  BvhMotion other = motion;
  other.joints.pop_back();
  for (auto& frame : other.rotations) frame.pop_back();
  for (auto& frame : other.translations) frame.pop_back();
  EXPECT_THROW(writer.Append(other), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
