#include "core/io/rig_changes_toml.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rotation/conversions.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::ExpectInputError;
using testing::WriteText;

TEST(RigChangesToml, RoundTripIsExact) {
  const std::filesystem::path path = testing::TempDir() / "rig_changes.toml";
  RigChange a;
  a.camera = "cam_03";
  a.from_frame = 137;
  a.cam_from_world =
      Rigid3d(QuaternionExp(Eigen::Vector3d(0.3, -2.1, 0.7)), Eigen::Vector3d(0.25, 1.125, 4.0625));
  RigChange b = a;
  b.camera = "cam 7";  // a name that needs quoting
  b.from_frame = 0;
  WriteRigChangesToml(path, {a, b}, "found by hamilton reconstruct\nsecond line");
  const std::vector<RigChange> back = ReadRigChangesToml(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].camera, "cam_03");
  EXPECT_EQ(back[0].from_frame, 137);
  EXPECT_EQ(back[1].camera, "cam 7");
  EXPECT_EQ(back[1].from_frame, 0);
  // exp(log(q)) round trips to rounding; translations are printed to read back exactly.
  EXPECT_LT(AngularDistance(back[0].cam_from_world.rotation, a.cam_from_world.rotation), 1e-12);
  EXPECT_EQ(back[0].cam_from_world.translation, a.cam_from_world.translation);
}

TEST(RigChangesToml, NoChangeIsAnEmptyList) {
  const std::filesystem::path path = testing::TempDir() / "rig_changes.toml";
  WriteRigChangesToml(path, {});
  EXPECT_TRUE(ReadRigChangesToml(path).empty());
  WriteText(path, "");
  EXPECT_TRUE(ReadRigChangesToml(path).empty());
}

TEST(RigChangesToml, BadChangesLeaveTheOldFile) {
  const std::filesystem::path path = testing::TempDir() / "rig_changes.toml";
  RigChange good;
  good.camera = "cam_01";
  WriteRigChangesToml(path, {good});
  RigChange bad = good;
  bad.from_frame = -1;
  EXPECT_THROW(WriteRigChangesToml(path, {bad}), std::invalid_argument);
  bad = good;
  bad.camera.clear();
  EXPECT_THROW(WriteRigChangesToml(path, {bad}), std::invalid_argument);
  EXPECT_EQ(ReadRigChangesToml(path).size(), 1u);  // untouched
}

TEST(RigChangesToml, MalformedFilesNameTheKey) {
  const std::filesystem::path path = testing::TempDir() / "rig_changes.toml";
  WriteText(path,
            "[[change]]\ncamera = \"cam_01\"\nfrom_frame = 3\nrotation = [0.0, 0.0, 0.0]\n"
            "translation = [0.0, 0.0, 0.0]\n\n[[change]]\ncamera = \"cam_02\"\nfrom_frame = -4\n"
            "rotation = [0.0, 0.0, 0.0]\ntranslation = [0.0, 0.0, 0.0]\n");
  ExpectInputError([&] { ReadRigChangesToml(path); }, path, "[[change]] 2.from_frame");
  WriteText(path,
            "[[change]]\ncamera = \"cam_01\"\nfrom_frame = 3\nrotation = [0.0, 0.0]\n"
            "translation = [0.0, 0.0, 0.0]\n");
  EXPECT_THROW(ReadRigChangesToml(path), InputError);
  WriteText(path, "[[change]]\nfrom_frame = 3\n");
  EXPECT_THROW(ReadRigChangesToml(path), InputError);
}

// A change with re-solved intrinsics carries rig.toml's `matrix` and `distortions`; one without
// them reads back without (the rig's intrinsics).
TEST(RigChangesToml, IntrinsicsRoundTripInRigTomlKeys) {
  const std::filesystem::path path = testing::TempDir() / "rig_changes.toml";
  RigChange a;
  a.camera = "cam_03";
  a.from_frame = 240;
  LensParameters lens;
  lens.intrinsics = {1256.25, 1255.125, 641.5, 511.75, -0.125, 0.0625, 0.0, 0.0, 0.0, 0, 0, 0};
  lens.num_distortion = 5;
  a.lens = lens;
  RigChange b = a;
  b.camera = "cam_04";
  b.lens.reset();
  WriteRigChangesToml(path, {a, b});
  const std::string text = testing::ReadText(path);
  EXPECT_NE(text.find("matrix = [[1256.25, 0.0, 641.5], [0.0, 1255.125, 511.75], [0.0, 0.0, 1.0]]"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("distortions = [-0.125, 0.0625, 0.0, 0.0, 0.0]"), std::string::npos) << text;
  const std::vector<RigChange> back = ReadRigChangesToml(path);
  ASSERT_EQ(back.size(), 2u);
  ASSERT_TRUE(back[0].lens.has_value());
  EXPECT_EQ(back[0].lens->intrinsics, lens.intrinsics);  // printed to read back exactly
  EXPECT_EQ(back[0].lens->num_distortion, 5);
  EXPECT_FALSE(back[1].lens.has_value());
}

TEST(RigChangesToml, BadIntrinsicsNameTheKey) {
  const std::filesystem::path path = testing::TempDir() / "rig_changes.toml";
  const std::string pose =
      "[[change]]\ncamera = \"cam_01\"\nfrom_frame = 3\nrotation = [0.0, 0.0, 0.0]\n"
      "translation = [0.0, 0.0, 0.0]\n";
  const std::string matrix =
      "matrix = [[1200.0, 0.0, 640.0], [0.0, 1200.0, 512.0], [0.0, 0.0, 1.0]]\n";
  WriteText(path, pose + matrix);  // distortions missing
  ExpectInputError([&] { ReadRigChangesToml(path); }, path, "[[change]] 1.distortions");
  WriteText(path, pose + "distortions = [0.0, 0.0, 0.0, 0.0]\n");  // matrix missing
  ExpectInputError([&] { ReadRigChangesToml(path); }, path, "[[change]] 1.matrix");
  WriteText(path, pose + matrix + "distortions = [0.0, 0.0, 0.0]\n");
  ExpectInputError([&] { ReadRigChangesToml(path); }, path, "[[change]] 1.distortions");
  WriteText(path, pose + "matrix = [[-5.0, 0.0, 640.0], [0.0, 1200.0, 512.0], [0.0, 0.0, 1.0]]\n" +
                      "distortions = [0.0, 0.0, 0.0, 0.0]\n");
  ExpectInputError([&] { ReadRigChangesToml(path); }, path, "[[change]] 1.matrix");
  WriteText(path, pose + "matrix = [[1200.0, 0.0, 640.0], [0.0, 1200.0, 512.0]]\n" +
                      "distortions = [0.0, 0.0, 0.0, 0.0]\n");
  ExpectInputError([&] { ReadRigChangesToml(path); }, path, "[[change]] 1.matrix");
  // The writer refuses what the reader would, and leaves the old file.
  RigChange bad;
  bad.camera = "cam_01";
  bad.lens = LensParameters{};  // zero focal lengths
  EXPECT_THROW(WriteRigChangesToml(path, {bad}), std::invalid_argument);
  bad.lens->intrinsics[kFx] = bad.lens->intrinsics[kFy] = 1200.0;
  bad.lens->intrinsics[kK1] = std::nan("");
  EXPECT_THROW(WriteRigChangesToml(path, {bad}), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
