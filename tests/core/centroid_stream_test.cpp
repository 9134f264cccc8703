// CentroidStreamReader and CentroidStreamWriter: overlapping frame ranges read as ReadCentroidCsv
// reads the whole file, lines cut by blocks, errors naming the file's line, and chunked writes
// byte for byte WriteCentroidCsv's.

#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "core/io/centroid_stream.h"
#include "core/io/text_io.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

CameraCentroids RandomCentroids(int frames, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> count(0, 4);
  std::uniform_real_distribution<double> pixel(0.0, 1280.0);
  CameraCentroids c;
  c.frames.resize(frames);
  for (auto& frame : c.frames)
    for (int i = count(rng); i > 0; --i) {
      Centroid centroid;
      centroid.pixel = {pixel(rng), pixel(rng)};
      centroid.radius = i % 2 ? 3.25 : -1.0;  // some radii empty
      frame.push_back(centroid);
    }
  return c;
}

std::string Text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void ExpectSameFrames(const CameraCentroids& whole, int first, const CameraCentroids& part) {
  for (size_t f = 0; f < part.frames.size(); ++f) {
    const std::vector<Centroid>& expected = whole.frames[first + f];
    ASSERT_EQ(part.frames[f].size(), expected.size()) << "frame " << first + f;
    for (size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(part.frames[f][i].pixel, expected[i].pixel);
      EXPECT_EQ(part.frames[f][i].radius, expected[i].radius);
    }
  }
}

TEST(CentroidStream, OverlappingRangesReadAsTheWholeFile) {
  const fs::path path = testing::TempDir() / "cam.csv";
  WriteCentroidCsv(path, RandomCentroids(300, 4));
  const CameraCentroids whole = ReadCentroidCsv(path, 300);
  // 97-byte blocks cut lines everywhere.
  CentroidStreamReader reader(path, 300, 97);
  for (int first = 0; first < 300; first += 50) {
    const int read_first = std::max(0, first - 10), count = std::min(70, 300 - read_first);
    ExpectSameFrames(whole, read_first, reader.Read(read_first, count));
  }
  EXPECT_EQ(reader.frames_seen(), static_cast<int>(whole.frames.size()));
}

// Frames before keep_from are handed over and forgotten; the ones after it are kept.
TEST(CentroidStream, HandsOverTheFramesNoLaterRangeNeeds) {
  const fs::path path = testing::TempDir() / "cam.csv";
  WriteCentroidCsv(path, RandomCentroids(100, 6));
  const CameraCentroids whole = ReadCentroidCsv(path, 100);
  CentroidStreamReader reader(path, 100);
  ExpectSameFrames(whole, 0, reader.Read(0, 60, 50));
  ExpectSameFrames(whole, 50, reader.Read(50, 50, 100));
  EXPECT_THROW(reader.Read(40, 10), std::invalid_argument);  // handed over already
}

TEST(CentroidStream, ReadToEndCountsTheFrames) {
  const fs::path path = testing::TempDir() / "cam.csv";
  CameraCentroids c = RandomCentroids(40, 2);
  c.frames.back().push_back(Centroid{{1.0, 2.0}, -1.0});
  WriteCentroidCsv(path, c);
  CentroidStreamReader reader(path, 0, 64);
  reader.ReadToEnd(1 << 30);
  EXPECT_TRUE(reader.at_end());
  EXPECT_EQ(reader.frames_seen(), 40);
}

TEST(CentroidStream, ErrorsNameTheFilesLine) {
  const fs::path path = testing::TempDir() / "bad.csv";
  std::ofstream(path) << "frame,x,y,radius\n0,1,2,3\n1,1,2,\n\n2,1,x,3\n";
  CentroidStreamReader reader(path, 10, 8);
  try {
    reader.Read(0, 10);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.place(), "line 5");
  }
}

TEST(CentroidStream, RowsOutOfFrameOrderAreAnError) {
  const fs::path path = testing::TempDir() / "unsorted.csv";
  std::ofstream(path) << "frame,x,y,radius\n0,1,2,3\n2,1,2,3\n1,1,2,3\n";
  CentroidStreamReader reader(path, 10);
  try {
    reader.Read(0, 10);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), "line 4");
    EXPECT_NE(std::string(e.what()).find("sorted by frame"), std::string::npos) << e.what();
  }
}

TEST(CentroidStream, FramesPastTheTakeAreAnError) {
  const fs::path path = testing::TempDir() / "long.csv";
  std::ofstream(path) << "frame,x,y,radius\n0,1,2,3\n12,1,2,3\n";
  CentroidStreamReader reader(path, 10);
  EXPECT_THROW(reader.Read(0, 10), InputError);
}

TEST(CentroidStream, ChunkedWritesAreWriteCentroidCsvsBytes) {
  const CameraCentroids c = RandomCentroids(120, 8);
  const fs::path whole = testing::TempDir() / "whole.csv";
  const fs::path streamed = testing::TempDir() / "streamed.csv";
  WriteCentroidCsv(whole, c);
  CentroidStreamWriter writer(streamed);
  for (int first = 0; first < 120; first += 50) {
    CameraCentroids part;
    part.frames.assign(c.frames.begin() + first, c.frames.begin() + std::min(120, first + 50));
    writer.Append(first, part);
  }
  EXPECT_FALSE(fs::exists(streamed));  // a temporary file until Finish
  writer.Finish();
  EXPECT_EQ(Text(streamed), Text(whole));
}

}  // namespace
}  // namespace hamilton
