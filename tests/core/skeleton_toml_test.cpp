#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/text_io.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::ExpectInputError;
using testing::Replace;
using testing::WriteText;

Skeleton SmallSkeleton() {
  Skeleton skeleton;
  skeleton.name = "humanoid";
  skeleton.segments = {{"pelvis", -1, {0.0, 0.0, 0.95}},
                       {"thigh_l", 0, {0.1, 0.0, -0.05}},
                       {"shank_l", 1, {0.0, 0.0, -0.42}},
                       {"spine", 0, {0.0, -0.01, 0.1}}};
  skeleton.markers = {{"LASI", 0, {0.12, 0.10, 0.03}, 1.0},
                      {"LKNE", 2, {0.05, 0.0, 0.0}, 0.5},
                      {"C7", 3, {0.0, -0.1, 0.3333333333333333}, 2.0}};
  return skeleton;
}

TEST(SkeletonToml, RoundTripIsExact) {
  const fs::path dir = testing::TempDir();
  const Skeleton skeleton = SmallSkeleton();
  WriteSkeletonToml(dir / "skeleton.toml", skeleton);
  const Skeleton back = ReadSkeletonToml(dir / "skeleton.toml");
  EXPECT_EQ(back.name, skeleton.name);
  ASSERT_EQ(back.segments.size(), skeleton.segments.size());
  for (size_t i = 0; i < skeleton.segments.size(); ++i) {
    EXPECT_EQ(back.segments[i].name, skeleton.segments[i].name);
    EXPECT_EQ(back.segments[i].parent, skeleton.segments[i].parent);
    EXPECT_EQ(back.segments[i].offset_in_parent, skeleton.segments[i].offset_in_parent);
  }
  ASSERT_EQ(back.markers.size(), skeleton.markers.size());
  for (size_t i = 0; i < skeleton.markers.size(); ++i) {
    EXPECT_EQ(back.markers[i].name, skeleton.markers[i].name);
    EXPECT_EQ(back.markers[i].segment, skeleton.markers[i].segment);
    EXPECT_EQ(back.markers[i].offset_in_segment, skeleton.markers[i].offset_in_segment);
    EXPECT_EQ(back.markers[i].weight, skeleton.markers[i].weight);
  }
  WriteSkeletonToml(dir / "again.toml", back);
  EXPECT_EQ(testing::ReadText(dir / "skeleton.toml"), testing::ReadText(dir / "again.toml"));
}

const char* kGood = R"([skeleton]
name = "humanoid"

[[segment]]
name = "pelvis"
parent = ""
offset = [0.0, 0.0, 0.95]

[[segment]]
name = "thigh_l"
parent = "pelvis"
offset = [0.1, 0.0, -0.05]

[[marker]]
name = "LASI"
segment = "pelvis"
offset = [0.12, 0.10, 0.03]

[[marker]]
name = "LTHI"
segment = "thigh_l"
offset = [0.05, 0.0, -0.2]
weight = 0.5
)";

TEST(SkeletonToml, ReadsTheDocumentedLayout) {
  const fs::path path = testing::TempDir() / "skeleton.toml";
  WriteText(path, kGood);
  const Skeleton skeleton = ReadSkeletonToml(path);
  ASSERT_EQ(skeleton.segments.size(), 2u);
  EXPECT_EQ(skeleton.segments[1].parent, 0);
  EXPECT_EQ(skeleton.markers[0].weight, 1.0);  // the default
  EXPECT_EQ(skeleton.markers[1].weight, 0.5);
  EXPECT_EQ(skeleton.markers[1].segment, 1);
  EXPECT_TRUE(skeleton.Check().empty());
}

TEST(SkeletonToml, BadInputNamesFileAndPlace) {
  const fs::path path = testing::TempDir() / "skeleton.toml";
  const auto read = [&] { ReadSkeletonToml(path); };
  const std::string good = kGood;
  WriteText(path, good.substr(0, good.find("offset = [0.1") + 12));
  ExpectInputError(read, path, "line 12");
  WriteText(path, Replace(good, "parent = \"pelvis\"", "parent = \"torso\""));
  ExpectInputError(read, path, "[[segment]] 2.parent");
  WriteText(path, Replace(good, "parent = \"pelvis\"", "parent = \"\""));
  ExpectInputError(read, path, "[[segment]] 2.parent");
  WriteText(path, Replace(good, "segment = \"thigh_l\"", "segment = \"arm\""));
  ExpectInputError(read, path, "[[marker]] 2.segment");
  WriteText(path, Replace(good, "offset = [0.12, 0.10, 0.03]", "offset = [0.12, 0.10]"));
  ExpectInputError(read, path, "[[marker]] 1.offset");
  WriteText(path, Replace(good, "weight = 0.5", "weight = -0.5"));
  ExpectInputError(read, path, "[[marker]] 2.weight");
  WriteText(path, Replace(good, "name = \"LTHI\"", "name = \"LASI\""));
  ExpectInputError(read, path, "used twice");  // from Skeleton::Check
  WriteText(path, Replace(good, "name = \"thigh_l\"", "name = \"pelvis\""));
  ExpectInputError(read, path, "used twice");
  WriteText(path, "[skeleton]\nname = \"empty\"\n");
  ExpectInputError(read, path, "no segments");
  WriteText(path, Replace(good, "[[segment]]\nname = \"pelvis\"", "[segment]\nname = \"pelvis\""));
  ExpectInputError(read, path, "");
}

}  // namespace
}  // namespace hamilton
