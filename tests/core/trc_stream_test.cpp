// TrcStreamWriter: chunked writes are WriteTrc's bytes but for the padded frame count, which is
// patched at Finish and read back by ReadTrc; temporary file + rename.

#include <fstream>
#include <sstream>

#include "core/io/trc.h"
#include "core/io/trc_stream.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

MarkerTrajectories Walk(int frames) {
  MarkerTrajectories t;
  t.rate_hz = 120.0;
  t.first_frame = 5;
  t.labels = {"LASI", "RASI", "LKNE"};
  t.Resize(frames);
  for (int f = 0; f < frames; ++f)
    for (int m = 0; m < 3; ++m)
      if ((f + m) % 7 != 0)
        t.Set(f, m, Eigen::Vector3d(0.01 * f, 0.2 * m, 1.0 - 0.001 * f), 0.001f);
  return t;
}

std::string Text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void WriteInChunks(const fs::path& path, const MarkerTrajectories& t, int chunk) {
  TrcStreamWriter writer(path, t.labels, t.rate_hz, t.first_frame);
  for (int f = 0; f < t.num_frames; f += chunk) {
    MarkerTrajectories part = t;
    const int count = std::min(chunk, t.num_frames - f);
    part.Resize(count);
    for (int g = 0; g < count; ++g)
      for (int m = 0; m < t.num_markers(); ++m)
        if (t.Valid(f + g, m)) part.Set(g, m, t.At(f + g, m), 0.001f);
    writer.Append(part);
  }
  writer.Finish();
}

TEST(TrcStream, BytesAreWriteTrcsButForThePaddedFrameCount) {
  const MarkerTrajectories t = Walk(95);
  const fs::path streamed = testing::TempDir() / "streamed.trc";
  const fs::path whole = testing::TempDir() / "streamed_whole.trc";
  WriteInChunks(streamed, t, 40);
  TrcWriteOptions options;
  options.path_file_name = "streamed.trc";
  WriteTrc(whole, t, options);
  std::string expected = Text(whole);
  const std::string counts = "120\t120\t95\t3\tmm\t120\t6\t95\n";
  const std::string padded = "120\t120\t95        \t3\tmm\t120\t6\t95        \n";
  const size_t at = expected.find(counts);
  ASSERT_NE(at, std::string::npos);
  expected.replace(at, counts.size(), padded);
  EXPECT_EQ(Text(streamed), expected);
}

TEST(TrcStream, ReadsBackWithThePatchedFrameCount) {
  const MarkerTrajectories t = Walk(61);
  const fs::path path = testing::TempDir() / "back.trc";
  WriteInChunks(path, t, 16);
  const MarkerTrajectories back = ReadTrc(path);
  ASSERT_EQ(back.num_frames, 61);
  EXPECT_EQ(back.first_frame, 5);
  EXPECT_EQ(back.labels, t.labels);
  for (int f = 0; f < 61; ++f)
    for (int m = 0; m < 3; ++m) {
      ASSERT_EQ(back.Valid(f, m), t.Valid(f, m)) << f << " " << m;
      if (t.Valid(f, m)) {
        EXPECT_MATRIX_NEAR(back.At(f, m), t.At(f, m), 1e-9);
      }
    }
  std::ifstream in(path);
  std::string line;
  for (int i = 0; i < 3; ++i) std::getline(in, line);
  EXPECT_NE(line.find("\t61        \t3\tmm\t"), std::string::npos) << line;
}

TEST(TrcStream, WritesThroughATemporaryFileRenamedAtFinish) {
  const fs::path dir = testing::TempDir();
  const fs::path path = dir / "markers.trc";
  const MarkerTrajectories t = Walk(4);
  {
    TrcStreamWriter abandoned(path, t.labels, t.rate_hz, 0);
    abandoned.Append(t);
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_TRUE(fs::is_empty(dir));
  TrcStreamWriter writer(path, t.labels, t.rate_hz, 0);
  writer.Append(t);
  EXPECT_FALSE(fs::exists(path));
  writer.Finish();
  EXPECT_EQ(ReadTrc(path).num_frames, 4);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace hamilton
