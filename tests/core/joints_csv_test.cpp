#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/text_io.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::ExpectInputError;
using testing::WriteText;

JointsTake RandomTake(int frames) {
  std::srand(11);
  JointsTake take;
  take.segments = {"pelvis", "thigh_l", "shank_l"};
  for (int f = 0; f < frames; ++f) {
    SkeletonPose pose;
    pose.root_translation = Eigen::Vector3d::Random();
    for (size_t s = 0; s < take.segments.size(); ++s)
      pose.rotations.push_back(Eigen::Quaterniond::UnitRandom());
    take.poses.push_back(pose);
  }
  take.poses[0].rotations[1] = Eigen::Quaterniond(-0.5, 0.5, -0.5, 0.5);  // kept as given
  return take;
}

TEST(JointsCsv, RoundTripIsExact) {
  const fs::path dir = testing::TempDir();
  const JointsTake take = RandomTake(20);
  WriteJointsCsv(dir / "joints.csv", take);
  const JointsTake back = ReadJointsCsv(dir / "joints.csv");
  EXPECT_EQ(back.segments, take.segments);
  ASSERT_EQ(back.poses.size(), take.poses.size());
  for (size_t f = 0; f < take.poses.size(); ++f) {
    EXPECT_EQ(back.poses[f].root_translation, take.poses[f].root_translation);
    for (size_t s = 0; s < take.segments.size(); ++s)
      EXPECT_EQ(back.poses[f].rotations[s].coeffs(), take.poses[f].rotations[s].coeffs());
  }
  EXPECT_EQ(back.poses[0].rotations[1].w(), -0.5);  // the writer does not flip hemispheres
  WriteJointsCsv(dir / "again.csv", back);
  EXPECT_EQ(testing::ReadText(dir / "joints.csv"), testing::ReadText(dir / "again.csv"));
}

TEST(JointsCsv, ReadsRowsInAnyOrder) {
  const fs::path path = testing::TempDir() / "joints.csv";
  WriteText(path,
            "frame,joint,w,x,y,z\n"
            "1,b,1,0,0,0\n1,a,0,1,0,0\n1,root,1,2,3\n"
            "0,root,0,0,0.9\n0,a,1,0,0,0\n0,b,0.7071067811865476,0.7071067811865476,0,0\n");
  const JointsTake take = ReadJointsCsv(path);
  EXPECT_EQ(take.segments, (std::vector<std::string>{"b", "a"}));
  ASSERT_EQ(take.poses.size(), 2u);
  EXPECT_EQ(take.poses[0].root_translation, Eigen::Vector3d(0, 0, 0.9));
  EXPECT_EQ(take.poses[1].rotations[1].x(), 1.0);
  EXPECT_NEAR(take.poses[0].rotations[0].norm(), 1.0, 1e-15);
}

TEST(JointsCsv, BadInputNamesFileAndPlace) {
  const fs::path path = testing::TempDir() / "joints.csv";
  const auto read = [&] { ReadJointsCsv(path); };
  const std::string head = "frame,joint,w,x,y,z\n0,root,0,0,1\n0,a,1,0,0,0\n";
  WriteText(path, head + "1,a,1,0,0,0\n");
  ExpectInputError(read, path, "frame 1: no 'frame,root");
  WriteText(path, head + "1,root,0,0,1\n1,b,1,0,0,0\n");
  ExpectInputError(read, path, "frame 0: no rotation of joint 'b'");
  WriteText(path, head + "0,a,1,0,0,0\n");
  ExpectInputError(read, path, "line 4: a second rotation");
  WriteText(path, head + "0,a,2,0,0,0\n");
  ExpectInputError(read, path, "line 4");
  WriteText(path, head + "0,pelvis,1,0,0\n");
  ExpectInputError(read, path, "line 4: a 5-field row must be");
  WriteText(path, head + "1,a,1,0,nan,0\n");
  ExpectInputError(read, path, "line 4: y must be finite");
  WriteText(path, head + "0,a,1,0,0\n0,a\n");
  ExpectInputError(read, path, "line 4");
  WriteText(path, head + "99999999999,root,0,0,1\n");
  ExpectInputError(read, path, "line 4: frame 99999999999 is out of range");
  WriteText(path, "frame,joint,qw,qx,qy,qz\n");
  ExpectInputError(read, path, "line 1");
}

}  // namespace
}  // namespace hamilton
