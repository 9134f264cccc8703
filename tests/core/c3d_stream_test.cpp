// C3dStreamWriter and C3dStreamReader: chunked writes read back by the whole-file reader, the
// frame count patched into the header (also past 65535 frames), temporary file + rename, and
// chunked reads of the real files of ../shared/data/c3d equal to the whole-file reader's.
// C3dCountedWriter: WriteC3dTrajectories's bytes, in chunks, also past 65535 frames.

#include <fstream>
#include <random>

#include "core/io/c3d.h"
#include "core/io/c3d_stream.h"
#include "tests/core/trajectories_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// Residuals up to 2.55 mm, so that WriteC3dTrajectories chooses the stream's 0.01 mm step too.
MarkerTrajectories RandomTrajectories(int markers, int frames, uint32_t seed) {
  return testing::RandomTrajectories(markers, frames, seed, 0.00254f, 0);
}

// Writes `t` through a stream writer in chunks of `chunk` frames.
void WriteInChunks(const fs::path& path, const MarkerTrajectories& t, int chunk) {
  C3dStreamWriter writer(path, t.labels, t.rate_hz, t.first_frame);
  for (int f = 0; f < t.num_frames; f += chunk)
    writer.Append(testing::Frames(t, f, std::min(chunk, t.num_frames - f)));
  EXPECT_EQ(writer.frames_written(), t.num_frames);
  writer.Finish();
}

std::vector<uint8_t> FileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

int HeaderWord(const std::vector<uint8_t>& bytes, int word) {  // 1-based, Intel
  return bytes[2 * (word - 1)] | bytes[2 * (word - 1) + 1] << 8;
}

TEST(C3dStream, ChunksReadBackAsTheWholeFileWriterWritesThem) {
  const MarkerTrajectories t = RandomTrajectories(7, 250, 3);
  const fs::path streamed = testing::TempDir() / "streamed.c3d";
  const fs::path whole = testing::TempDir() / "whole.c3d";
  WriteInChunks(streamed, t, 64);
  WriteC3dTrajectories(whole, t);
  const C3dFile a = ReadC3d(streamed), b = ReadC3d(whole);
  EXPECT_TRUE(a.warnings.empty());
  ASSERT_EQ(a.num_frames, 250);
  ASSERT_EQ(a.num_points, 7);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_EQ(a.scale, b.scale);
  EXPECT_EQ(a.PointLabels(), b.PointLabels());
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {  // the same samples, bit for bit
    ASSERT_EQ(a.points[i].residual, b.points[i].residual) << i;
    ASSERT_EQ(a.points[i].camera_mask, b.points[i].camera_mask) << i;
    if (!a.points[i].Valid()) continue;
    ASSERT_EQ(a.points[i].x, b.points[i].x) << i;
    ASSERT_EQ(a.points[i].y, b.points[i].y) << i;
    ASSERT_EQ(a.points[i].z, b.points[i].z) << i;
  }
}

TEST(C3dStream, PatchesTheFrameCountIntoTheHeader) {
  const MarkerTrajectories t = RandomTrajectories(3, 100, 5);
  const fs::path path = testing::TempDir() / "patched.c3d";
  WriteInChunks(path, t, 33);
  const std::vector<uint8_t> bytes = FileBytes(path);
  EXPECT_EQ(HeaderWord(bytes, 4), 1);    // first frame, 1-based
  EXPECT_EQ(HeaderWord(bytes, 5), 100);  // last frame
  EXPECT_EQ(bytes.size() % 512, 0u);
  const C3dFile file = ReadC3d(path);
  const C3dParameter* frames = file.Find("POINT", "FRAMES");
  ASSERT_NE(frames, nullptr);
  EXPECT_EQ(frames->Number(), 100.0);
  ASSERT_NE(file.Find("TRIAL", "ACTUAL_END_FIELD"), nullptr);
  EXPECT_EQ(file.Find("TRIAL", "ACTUAL_END_FIELD")->ints[0], 100);
}

TEST(C3dStream, TakesPast65535FramesCountThroughTrial) {
  MarkerTrajectories t;
  t.rate_hz = 240.0;
  t.labels = {"A"};
  const int frames = 70000;
  t.Resize(frames);
  for (int f = 0; f < frames; f += 1000) t.Set(f, 0, Eigen::Vector3d(f * 1e-5, 0.0, 1.0), 0.001f);
  const fs::path path = testing::TempDir() / "long.c3d";
  WriteInChunks(path, t, 16384);
  const std::vector<uint8_t> bytes = FileBytes(path);
  EXPECT_EQ(HeaderWord(bytes, 5), 0xFFFF);  // saturated: the count is in TRIAL
  const MarkerTrajectories back = ReadC3dTrajectories(path);
  ASSERT_EQ(back.num_frames, frames);
  EXPECT_TRUE(back.Valid(69000, 0));
  EXPECT_NEAR(back.At(69000, 0).x(), 0.69, 1e-6);
  EXPECT_FALSE(back.Valid(69001, 0));
}

TEST(C3dStream, WritesThroughATemporaryFileRenamedAtFinish) {
  const fs::path dir = testing::TempDir();
  const fs::path path = dir / "markers.c3d";
  const MarkerTrajectories t = RandomTrajectories(2, 10, 1);
  {
    std::ofstream(path) << "the previous result";
    C3dStreamWriter abandoned(path, t.labels, t.rate_hz, 0);
    abandoned.Append(t);
  }  // destroyed without Finish: the target is untouched, no temporary file left
  EXPECT_EQ(FileBytes(path).size(), std::string("the previous result").size());
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  C3dStreamWriter writer(path, t.labels, t.rate_hz, 0);
  writer.Append(t);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
  EXPECT_EQ(FileBytes(path).size(), std::string("the previous result").size());
  writer.Finish();
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  EXPECT_EQ(ReadC3dTrajectories(path).num_frames, 10);
}

TEST(C3dStream, RefusesAChunkWithOtherLabels) {
  const MarkerTrajectories t = RandomTrajectories(2, 10, 1);
  C3dStreamWriter writer(testing::TempDir() / "x.c3d", t.labels, t.rate_hz, 0);
  MarkerTrajectories other = t;
  other.labels[1] = "other";
  EXPECT_THROW(writer.Append(other), std::invalid_argument);
}

void ExpectSameSamples(const MarkerTrajectories& whole, const MarkerTrajectories& chunk,
                       int offset) {
  for (int f = 0; f < chunk.num_frames; ++f)
    for (int m = 0; m < chunk.num_markers(); ++m) {
      const size_t i = whole.Index(offset + f, m), j = chunk.Index(f, m);
      ASSERT_EQ(whole.residuals[i], chunk.residuals[j]) << offset + f << " " << m;
      ASSERT_EQ(whole.camera_masks[i], chunk.camera_masks[j]);
      if (whole.residuals[i] >= 0.0f) {
        ASSERT_EQ(whole.positions[i], chunk.positions[j]);
      }
    }
}

// Reads `path` in chunks of `chunk` frames and compares every sample with ReadC3dTrajectories.
void ExpectChunkedReadEqualsWholeRead(const fs::path& path, int chunk) {
  const MarkerTrajectories whole = ReadC3dTrajectories(path);
  C3dStreamReader reader(path);
  ASSERT_EQ(reader.num_frames(), whole.num_frames) << path;
  int frames = 0;
  while (true) {
    const MarkerTrajectories part = reader.Read(chunk);
    if (part.num_frames == 0) break;
    ASSERT_EQ(part.labels, whole.labels);
    EXPECT_EQ(part.first_frame, whole.first_frame + frames);
    ExpectSameSamples(whole, part, frames);
    frames += part.num_frames;
  }
  EXPECT_EQ(frames, whole.num_frames) << path;
}

TEST(C3dStream, ReadsTheRealFilesInChunksAsTheWholeFileReaderDoes) {
  HAMILTON_REQUIRE_SHARED(data, "c3d");
  int files = 0;
  for (const char* name : {"c3d.org/sample01/Eb015pi.c3d", "c3d.org/sample01/Eb015vr.c3d",
                           "c3d.org/sample01/Eb015si.c3d", "btk-pig/PiG_Motion-FlatFoot-Full.c3d",
                           "ezc3d/Vicon.c3d", "btk-others/Gait.c3d"}) {
    const fs::path path = data / name;
    if (!fs::exists(path)) continue;
    ++files;
    ExpectChunkedReadEqualsWholeRead(path, 37);
  }
  EXPECT_GT(files, 0) << "none of the listed files is in " << data;
}

TEST(C3dStream, StreamedFileReadsBackInChunks) {
  const MarkerTrajectories t = RandomTrajectories(5, 120, 9);
  const fs::path path = testing::TempDir() / "round.c3d";
  WriteInChunks(path, t, 50);
  ExpectChunkedReadEqualsWholeRead(path, 31);
}

// Writes `t` through a counted writer in chunks of `chunk` frames.
void WriteCountedInChunks(const fs::path& path, const MarkerTrajectories& t, int chunk) {
  C3dCountedWriter writer(path, C3dMetadataFromTrajectories(t, t.num_frames, C3dMaxResidualMm(t)));
  for (int f = 0; f < t.num_frames; f += chunk)
    writer.Append(testing::Frames(t, f, std::min(chunk, t.num_frames - f)));
  EXPECT_EQ(writer.frames_written(), t.num_frames);
  writer.Finish();
}

TEST(C3dCountedWriter, WritesTheWholeFileWritersBytesInChunks) {
  const fs::path dir = testing::TempDir();
  // Residuals up to 4 mm: a POINT:SCALE above the 0.01 mm floor, from the largest residual.
  const MarkerTrajectories t = testing::RandomTrajectories(5, 301, 3, 0.004f, 12);
  WriteC3dTrajectories(dir / "whole.c3d", t);
  for (int chunk : {1, 7, 301, 1000}) {
    WriteCountedInChunks(dir / "counted.c3d", t, chunk);
    EXPECT_EQ(FileBytes(dir / "counted.c3d"), FileBytes(dir / "whole.c3d")) << chunk;
  }
}

TEST(C3dCountedWriter, WritesTheWholeFileWritersBytesPast65535Frames) {
  const fs::path dir = testing::TempDir();
  const MarkerTrajectories t = RandomTrajectories(1, 70000, 4);
  WriteC3dTrajectories(dir / "whole.c3d", t);
  WriteCountedInChunks(dir / "counted.c3d", t, 30000);
  EXPECT_EQ(FileBytes(dir / "counted.c3d"), FileBytes(dir / "whole.c3d"));
}

TEST(C3dCountedWriter, RefusesOtherCountsAndLabelsAndLeavesNoFile) {
  const fs::path dir = testing::TempDir();
  const MarkerTrajectories t = RandomTrajectories(3, 10, 5);
  {
    C3dCountedWriter writer(dir / "short.c3d", C3dMetadataFromTrajectories(t, 11, 1.0f));
    writer.Append(t);
    EXPECT_THROW(writer.Finish(), std::invalid_argument);  // 10 of 11 frames
    EXPECT_THROW(writer.Append(RandomTrajectories(3, 2, 5)), std::invalid_argument);  // 12
    EXPECT_THROW(writer.Append(RandomTrajectories(2, 1, 5)), std::invalid_argument);  // labels
  }
  EXPECT_FALSE(fs::exists(dir / "short.c3d"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 0);
}

}  // namespace
}  // namespace hamilton
