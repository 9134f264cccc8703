// ReconstructSessionWindowed: a take longer than the window is read, reconstructed and written
// window by window with the whole-take run's results; a take within the window gives every byte
// ReconstructSession gives; a long take without a marker set goes the whole-take way and says so.

#include <fstream>
#include <sstream>

#include "core/io/c3d.h"
#include "core/io/reconstruction_toml.h"
#include "core/io/trc.h"
#include "reconstruct/windowed_session.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// `tiny` with the true rig and, when `skeleton`, the true skeleton (this tests the windowing).
fs::path TinySession(const fs::path& dir, bool skeleton = true) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.seed = 5;
  WriteSyntheticSession(GenerateSyntheticSession(options), dir);
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  if (skeleton) fs::copy_file(dir / "truth" / "skeleton.toml", dir / "skeleton.toml");
  return dir;
}

std::string Bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

WindowOptions SmallWindows() {
  WindowOptions window;
  window.window_s = 0.4;
  window.overlap_s = 0.25;
  return window;
}

TEST(WindowedSession, LongTakeWindowByWindowGivesTheWholeTakesResults) {
  const fs::path temp = testing::TempDir();  // one per test: a second call would empty it
  const fs::path whole = TinySession(temp / "whole"), windowed = TinySession(temp / "windowed");
  const ReconstructSummary expected = ReconstructSession(whole);
  const WindowedSessionSummary got = ReconstructSessionWindowed(windowed, {}, SmallWindows());
  EXPECT_EQ(got.windows, 3);
  EXPECT_TRUE(got.whole_take_reason.empty());
  EXPECT_EQ(got.reconstruct.frames, expected.frames);
  for (const char* name : {"markers.c3d", "markers.trc"}) {
    SCOPED_TRACE(name);
    const bool c3d = std::string(name) == "markers.c3d";
    const fs::path a = whole / "results" / name, b = windowed / "results" / name;
    const MarkerTrajectories x = c3d ? ReadC3dTrajectories(a) : ReadTrc(a);
    const MarkerTrajectories y = c3d ? ReadC3dTrajectories(b) : ReadTrc(b);
    ASSERT_EQ(y.labels, x.labels);
    ASSERT_EQ(y.num_frames, x.num_frames);
    for (size_t i = 0; i < x.positions.size(); ++i) {
      ASSERT_EQ(y.residuals[i] >= 0.0f, x.residuals[i] >= 0.0f) << i;
      if (x.residuals[i] >= 0.0f) {
        ASSERT_LT((y.positions[i] - x.positions[i]).norm(), 1e-9) << i;
      }
    }
  }
  EXPECT_TRUE(fs::exists(windowed / "results" / "labels.csv"));
  EXPECT_TRUE(fs::exists(windowed / "results" / "fills.csv"));
  EXPECT_TRUE(fs::exists(windowed / "results" / "rig_changes.toml"));
  // What was found is counted over the window cores, so it is the whole take's.
  const ReconstructionFigures a = ReadReconstructionToml(whole / "results" / "reconstruction.toml");
  const ReconstructionFigures b =
      ReadReconstructionToml(windowed / "results" / "reconstruction.toml");
  EXPECT_EQ(b.frames, a.frames);
  EXPECT_EQ(b.centroids, a.centroids);
  EXPECT_EQ(b.reflections, a.reflections);
  EXPECT_EQ(b.masked_centroids, a.masked_centroids);
  EXPECT_EQ(b.ghost_points, a.ghost_points);
  EXPECT_EQ(b.ghosts_per_second, a.ghosts_per_second);
  ASSERT_EQ(b.cameras.size(), a.cameras.size());
  for (size_t c = 0; c < a.cameras.size(); ++c) {
    EXPECT_EQ(b.cameras[c].name, a.cameras[c].name);
    EXPECT_EQ(b.cameras[c].centroids, a.cameras[c].centroids);
    EXPECT_EQ(b.cameras[c].reflections, a.cameras[c].reflections);
    EXPECT_EQ(b.cameras[c].masked_centroids, a.cameras[c].masked_centroids);
  }
}

TEST(WindowedSession, TakeWithinTheWindowIsByteForByteReconstructSession) {
  const fs::path temp = testing::TempDir();  // one per test: a second call would empty it
  const fs::path whole = TinySession(temp / "whole"), windowed = TinySession(temp / "windowed");
  ReconstructSession(whole);
  const WindowedSessionSummary got = ReconstructSessionWindowed(windowed);  // 60 s windows
  EXPECT_EQ(got.windows, 1);
  for (const char* name :
       {"markers.c3d", "markers.trc", "labels.csv", "fills.csv", "rig_changes.toml"})
    EXPECT_EQ(Bytes(windowed / "results" / name), Bytes(whole / "results" / name)) << name;
}

TEST(WindowedSession, LongTakeWithoutAMarkerSetGoesTheWholeTakeWay) {
  const fs::path dir = TinySession(testing::TempDir() / "unlabelled", /*skeleton=*/false);
  const WindowedSessionSummary got = ReconstructSessionWindowed(dir, {}, SmallWindows());
  EXPECT_EQ(got.windows, 1);
  EXPECT_NE(got.whole_take_reason.find("skeleton.toml"), std::string::npos)
      << got.whole_take_reason;
  EXPECT_TRUE(fs::exists(dir / "results" / "markers.c3d"));
}

}  // namespace
}  // namespace hamilton
