#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/text_io.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::ExpectInputError;
using testing::ReadText;
using testing::WriteText;

TEST(CentroidCsv, RoundTripIsExact) {
  const fs::path dir = testing::TempDir();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1280.0);
  CameraCentroids centroids;
  centroids.frames.resize(50);
  for (size_t f = 0; f < centroids.frames.size(); ++f) {
    if (f % 7 == 3) continue;  // frames without detections
    for (int i = 0; i < 5; ++i) {
      Centroid c;
      c.pixel = {u(rng), u(rng)};
      c.radius = i == 2 ? -1.0 : u(rng) / 100.0;
      centroids.frames[f].push_back(c);
    }
  }
  WriteCentroidCsv(dir / "cam.csv", centroids);
  const CameraCentroids back = ReadCentroidCsv(dir / "cam.csv", 50);
  ASSERT_EQ(back.frames.size(), 50u);
  for (size_t f = 0; f < centroids.frames.size(); ++f) {
    ASSERT_EQ(back.frames[f].size(), centroids.frames[f].size()) << f;
    for (size_t i = 0; i < centroids.frames[f].size(); ++i) {
      EXPECT_EQ(back.frames[f][i].pixel, centroids.frames[f][i].pixel);
      EXPECT_EQ(back.frames[f][i].radius, centroids.frames[f][i].radius);
    }
  }
  WriteCentroidCsv(dir / "again.csv", back);
  EXPECT_EQ(ReadText(dir / "cam.csv"), ReadText(dir / "again.csv"));
}

TEST(CentroidCsv, ReadsTheBalletCapture) {
  HAMILTON_REQUIRE_SHARED(path, "sessions/ballet-8cam/capture/cam_01.csv");
  const CameraCentroids centroids = ReadCentroidCsv(path, 397);
  ASSERT_EQ(centroids.frames.size(), 397u);
  size_t total = 0;
  for (const auto& frame : centroids.frames) total += frame.size();
  EXPECT_EQ(total, 14554u);  // the file's lines minus the header
  ASSERT_FALSE(centroids.frames[0].empty());
  EXPECT_EQ(centroids.frames[0][0].pixel.x(), 644.3159);
  EXPECT_EQ(centroids.frames[0][0].pixel.y(), 701.8971);
  EXPECT_EQ(centroids.frames[0][0].radius, 4.0);
  // Too few frames: the first row past the end is named.
  ExpectInputError([&] { ReadCentroidCsv(path, 10); }, path, "frame 10 is out of range");
  // 0: as many frames as the file holds (its last row is in frame 396).
  const CameraCentroids unsized = ReadCentroidCsv(path, 0);
  EXPECT_EQ(unsized.frames.size(), 397u);
  EXPECT_EQ(unsized.frames[0][0].pixel, centroids.frames[0][0].pixel);
}

TEST(CentroidCsv, ReadsEveryBalletCamera) {
  HAMILTON_REQUIRE_SHARED(dir, "sessions/ballet-8cam/capture");
  for (int camera = 1; camera <= 8; ++camera) {
    char name[16];
    std::snprintf(name, sizeof(name), "cam_%02d.csv", camera);
    const CameraCentroids centroids = ReadCentroidCsv(dir / name, 397);
    size_t total = 0;
    for (const auto& frame : centroids.frames) {
      total += frame.size();
      for (const Centroid& c : frame) {
        EXPECT_TRUE(c.pixel.x() > -0.5 && c.pixel.x() < 1279.5) << name;
        EXPECT_TRUE(c.pixel.y() > -0.5 && c.pixel.y() < 1023.5) << name;
      }
    }
    EXPECT_GT(total, 397u * 20) << name;  // 41 markers, 10 % dropouts, some out of view
  }
}

TEST(CentroidCsv, AcceptsUnsortedRowsEmptyRadiusAndCrLf) {
  const fs::path path = testing::TempDir() / "cam.csv";
  WriteText(path, "frame,x,y,radius\r\n2,1.5,2.5,\r\n0,3,4,1.25\r\n\r\n2,+5e2,-6,0\r\n");
  const CameraCentroids c = ReadCentroidCsv(path, 3);
  ASSERT_EQ(c.frames.size(), 3u);
  EXPECT_EQ(c.frames[0].size(), 1u);
  EXPECT_TRUE(c.frames[1].empty());
  ASSERT_EQ(c.frames[2].size(), 2u);
  EXPECT_EQ(c.frames[2][0].radius, -1.0);
  EXPECT_EQ(c.frames[2][1].pixel.x(), 500.0);
  EXPECT_EQ(c.frames[0][0].radius, 1.25);
  // A file without the radius column.
  WriteText(path, "frame,x,y\n0,1,2\n");
  EXPECT_EQ(ReadCentroidCsv(path, 1).frames[0][0].radius, -1.0);
}

TEST(CentroidCsv, BadInputNamesFileAndLine) {
  const fs::path path = testing::TempDir() / "cam.csv";
  const auto read = [&] { ReadCentroidCsv(path, 10); };
  const std::string header = "frame,x,y,radius\n0,1,2,3\n";
  WriteText(path, header + "1,nan,2,3\n");
  ExpectInputError(read, path, "line 3: x must be finite");
  WriteText(path, header + "1,1,inf,3\n");
  ExpectInputError(read, path, "line 3: y must be finite");
  WriteText(path, header + "\n1,1,2\n");
  ExpectInputError(read, path, "line 4: expected 4");
  WriteText(path, header + "1,1,2,3,4\n");
  ExpectInputError(read, path, "line 3: expected 4");
  WriteText(path, header + "-1,1,2,3\n");
  ExpectInputError(read, path, "line 3: frame -1 is out of range");
  WriteText(path, header + "1.5,1,2,3\n");
  ExpectInputError(read, path, "line 3: frame");
  WriteText(path, header + "1,1x,2,3\n");
  ExpectInputError(read, path, "line 3: x '1x' is not a number");
  WriteText(path, header + "1,1,2,-3\n");
  ExpectInputError(read, path, "line 3: radius");
  WriteText(path, "frame,y,x,radius\n");
  ExpectInputError(read, path, "line 1: expected the header");
  WriteText(path, "");
  ExpectInputError(read, path, "line 1");
  ExpectInputError([&] { ReadCentroidCsv(path.parent_path() / "absent.csv", 1); },
                   path.parent_path() / "absent.csv", "cannot open");
}

TEST(CentroidCsv, FailedWriteLeavesOldFileUntouched) {
  const fs::path dir = testing::TempDir();
  const fs::path path = dir / "cam.csv";
  const std::string old_text = "frame,x,y,radius\n0,1,2,3\n";
  WriteText(path, old_text);
  CameraCentroids centroids;
  centroids.frames.resize(1000);
  for (auto& frame : centroids.frames) frame.assign(50, Centroid{{1.0 / 3.0, 2.0 / 3.0}, 1.5});
  {
    const testing::FileSizeLimit limit(64 * 1024);  // the new file is ~2 MB: "disk full"
    EXPECT_THROW(WriteCentroidCsv(path, centroids), std::runtime_error);
  }
  EXPECT_EQ(ReadText(path), old_text);
  for (const auto& entry : fs::directory_iterator(dir))
    EXPECT_EQ(entry.path().filename(), "cam.csv") << "left behind: " << entry.path();
}

}  // namespace
}  // namespace hamilton
