// TrcStreamWriter: chunked writes are WriteTrc's bytes but for the padded frame count, which is
// patched at Finish and read back by ReadTrc; temporary file + rename. TrcStreamReader: its chunks
// joined are what ReadTrc reads, on the TRC files of ../shared/data/trc and on the header's odd
// cases; a bad row names the same line.

#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/io/trc.h"
#include "core/io/trc_stream.h"
#include "tests/core/trajectories_testing.h"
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

void ExpectStreamReadsAsReadTrc(const fs::path& path, int chunk_frames) {
  SCOPED_TRACE(path.string() + ", chunks of " + std::to_string(chunk_frames));
  const MarkerTrajectories whole = ReadTrc(path);
  TrcStreamReader reader(path);
  EXPECT_EQ(reader.labels(), whole.labels);
  EXPECT_EQ(reader.rate_hz(), whole.rate_hz);
  const MarkerTrajectories streamed = testing::ReadInChunks(reader, chunk_frames);
  testing::ExpectSameTrajectories(streamed, whole);
  EXPECT_EQ(reader.frames_read(), whole.num_frames);
}

TEST(TrcStreamReader, ReadsTheSharedTrcFilesAsReadTrc) {
  for (const char* name : {"trc/Gait.trc", "trc/rajagopal_motion_capture_walk.trc",
                           "trc/MOTEK/T.trc", "trc/MOTEK/ballet_reduced.trc"}) {
    HAMILTON_REQUIRE_SHARED(path, name);
    for (int chunk : {1, 97, 1 << 20}) ExpectStreamReadsAsReadTrc(path, chunk);
  }
}

TEST(TrcStreamReader, ReadsWhatItsWriterWrote) {
  const MarkerTrajectories t = Walk(95);
  const fs::path path = testing::TempDir() / "markers.trc";
  WriteInChunks(path, t, 40);
  ExpectStreamReadsAsReadTrc(path, 13);
  TrcStreamReader reader(path);
  EXPECT_EQ(testing::ReadInChunks(reader, 13).first_frame, 5);
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

TEST(TrcStreamReader, HeaderOddities) {
  // A byte-order mark and CRLF line ends; no X1 Y1 Z1 row (line 5 is data); blank lines; cm.
  const fs::path path = testing::TempDir() / "odd.trc";
  WriteText(path,
            "\xEF\xBB\xBFPathFileType\t4\t(X/Y/Z)\todd.trc\r\n"
            "DataRate\tUnits\r\n100\tcm\r\n"
            "Frame#\tTime\tA\t\t\tB\r\n"
            "3\t0.02\t1\t2\t3\t4\t5\t6\r\n\r\n"
            "4\t0.03\t\t\t\t4\t5\t6\r\n"
            "5\t0.04\t1\t2\t3\r\n");
  ExpectStreamReadsAsReadTrc(path, 1);
  ExpectStreamReadsAsReadTrc(path, 2);
  TrcStreamReader reader(path);
  const MarkerTrajectories t = reader.Read(10);
  ASSERT_EQ(t.num_frames, 3);
  EXPECT_EQ(t.first_frame, 2);
  EXPECT_FALSE(t.Valid(1, 0));
  EXPECT_FALSE(t.Valid(2, 1));
  EXPECT_NEAR(t.At(0, 1).z(), 0.06, 1e-12);
  EXPECT_EQ(reader.Read(10).num_frames, 0);
}

TEST(TrcStreamReader, ABadRowNamesItsLineAsReadTrcDoes) {
  const fs::path path = testing::TempDir() / "bad.trc";
  WriteText(path,
            "PathFileType\t4\t(X/Y/Z)\tbad.trc\nDataRate\tUnits\n100\tmm\n"
            "Frame#\tTime\tA\n\tX1\tY1\tZ1\n\n1\t0\t1\t2\t3\n2\t0.01\t1\tx\t3\n");
  std::string whole_error, stream_error;
  try {
    ReadTrc(path);
  } catch (const InputError& e) {
    whole_error = e.what();
  }
  TrcStreamReader reader(path);
  EXPECT_EQ(reader.Read(1).num_frames, 1);
  try {
    reader.Read(1);
  } catch (const InputError& e) {
    stream_error = e.what();
  }
  EXPECT_NE(whole_error.find("line 8"), std::string::npos) << whole_error;
  EXPECT_EQ(stream_error, whole_error);
}

TEST(TrcStreamReader, ATruncatedHeaderIsAnInputError) {
  const fs::path path = testing::TempDir() / "short.trc";
  WriteText(path, "PathFileType\t4\t(X/Y/Z)\tshort.trc\nDataRate\tUnits\n100\tmm\n");
  EXPECT_THROW(TrcStreamReader reader(path), InputError);
  EXPECT_THROW(TrcStreamReader reader(testing::TempDir() / "absent.trc"), InputError);
}

}  // namespace
}  // namespace hamilton
