// WriteLongSyntheticSession: the capture take written chunk by chunk; its first chunk is the
// ordinary session's capture, later chunks continue the walk, session.toml counts every frame and
// no per-frame truth is left.

#include "synthetic/long_take.h"
#include "core/io/text_io.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

TEST(LongTake, WritesTheCaptureChunkByChunk) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");  // 6 cameras, 120 Hz
  options.duration_s = 2.5;
  const fs::path dir = testing::TempDir() / "long";
  LongTakeOptions long_take;
  long_take.chunk_s = 1.0;
  const LongTakeSummary summary = WriteLongSyntheticSession(options, dir, long_take);
  EXPECT_EQ(summary.frames, 300);
  EXPECT_EQ(summary.chunks, 3);
  const SessionConfig config = ReadSessionToml(dir / "session.toml");
  EXPECT_EQ(config.frames, 300);

  SyntheticSessionOptions first = options;
  first.duration_s = 1.0;
  const SyntheticSession ordinary = GenerateSyntheticSession(first);
  size_t centroids = 0;
  for (size_t c = 0; c < ordinary.rig.cameras.size(); ++c) {
    const CameraCentroids read =
        ReadCentroidCsv(dir / "capture" / (ordinary.rig.cameras[c].name + ".csv"), 300);
    for (int f = 0; f < 300; ++f) centroids += read.frames[f].size();
    for (int f = 0; f < 120; ++f) {  // chunk 0 is the ordinary session's capture
      ASSERT_EQ(read.frames[f].size(), ordinary.capture.centroids[c].frames[f].size()) << f;
      for (size_t i = 0; i < read.frames[f].size(); ++i)
        EXPECT_EQ(read.frames[f][i].pixel, ordinary.capture.centroids[c].frames[f][i].pixel);
    }
    // Later chunks see the walk as much as the first chunk's walking frames do.
    size_t late = 0;
    for (int f = 120; f < 300; ++f) late += read.frames[f].size();
    EXPECT_GT(late, 180u * 20u) << ordinary.rig.cameras[c].name;
  }
  EXPECT_EQ(centroids, summary.centroids);
  EXPECT_TRUE(fs::exists(dir / "truth" / "skeleton.toml"));
  EXPECT_TRUE(fs::exists(dir / "truth" / "rig.toml"));
  EXPECT_FALSE(fs::exists(dir / "truth" / "markers.trc"));
  EXPECT_FALSE(fs::exists(dir / "truth" / "centroid_kinds"));
}

TEST(LongTake, NeedsTheWalkFromItsStart) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.motion_start_s = 1.0;
  EXPECT_THROW(WriteLongSyntheticSession(options, testing::TempDir() / "x"), std::invalid_argument);
  LongTakeOptions bad;
  bad.chunk_s = 0.0;
  EXPECT_FALSE(bad.Check().empty());
}

}  // namespace
}  // namespace hamilton
