#include "core/io/rig_changes_toml.h"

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

}  // namespace
}  // namespace hamilton
