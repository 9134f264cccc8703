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

TEST(CornersCsv, RoundTripIsExact) {
  const fs::path dir = testing::TempDir();
  CameraCorners corners;
  corners.frames.resize(4);
  corners.frames[0] = {{0, {10.125, 20.0 / 3.0}}, {5, {-0.5, 1023.4999999999999}}};
  corners.frames[3] = {{23, {640.1, 512.2}}};
  WriteCornersCsv(dir / "cam.corners.csv", corners);
  const CameraCorners back = ReadCornersCsv(dir / "cam.corners.csv");
  ASSERT_EQ(back.frames.size(), 4u);  // one past the largest frame
  for (size_t f = 0; f < 4; ++f) {
    ASSERT_EQ(back.frames[f].size(), corners.frames[f].size());
    for (size_t i = 0; i < corners.frames[f].size(); ++i) {
      EXPECT_EQ(back.frames[f][i].corner_id, corners.frames[f][i].corner_id);
      EXPECT_EQ(back.frames[f][i].pixel, corners.frames[f][i].pixel);
    }
  }
  EXPECT_EQ(ReadCornersCsv(dir / "cam.corners.csv", 10).frames.size(), 10u);
}

TEST(CornersCsv, BadInputNamesFileAndLine) {
  const fs::path path = testing::TempDir() / "cam.corners.csv";
  const auto read = [&] { ReadCornersCsv(path); };
  const std::string header = "frame,corner_id,x,y\n";
  WriteText(path, header + "0,1,2,3\n0,-1,2,3\n");
  ExpectInputError(read, path, "line 3: corner_id");
  WriteText(path, header + "0,1,2,NaN\n");
  ExpectInputError(read, path, "line 2: y must be finite");
  WriteText(path, header + "0,1,2\n");
  ExpectInputError(read, path, "line 2: expected 4");
  WriteText(path, header + "5,1,2,3\n");
  ExpectInputError([&] { ReadCornersCsv(path, 5); }, path, "line 2: frame 5 is out of range");
  WriteText(path, "frame,x,y,radius\n");
  ExpectInputError(read, path, "line 1: expected the header 'frame,corner_id,x,y'");
}

}  // namespace
}  // namespace hamilton
