// Reconstruction of a session no code of ours wrote: ../shared/data/sessions/ballet-8cam (real
// ballet trajectories, 41 markers, 8 cameras at 120 Hz, 0.15 px noise, 10 % dropouts, no
// skeleton.toml). Triangulating each marker from its own noisy views with the correspondence known
// gives 0.512 mm RMSE: a good reconstruction comes close.
#include <filesystem>

#include <gtest/gtest.h>

#include "core/io/c3d.h"
#include "core/io/trc.h"
#include "reconstruct/reconstruct_session.h"
#include "tests/reconstruct/reconstruct_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

TEST(BalletSession, UnlabelledTracksMatchTruth) {
  HAMILTON_REQUIRE_SHARED(source, "sessions/ballet-8cam");
  const fs::path dir = testing::TempDir() / "ballet";
  fs::create_directories(dir / "capture");
  for (const char* file : {"session.toml", "rig.toml"}) fs::copy_file(source / file, dir / file);
  for (const fs::directory_entry& e : fs::directory_iterator(source / "capture"))
    fs::copy_file(e.path(), dir / "capture" / e.path().filename());

  const ReconstructSummary summary = ReconstructSession(dir);
  EXPECT_EQ(summary.frames, 397);
  EXPECT_FALSE(summary.labelled);
  EXPECT_NEAR(summary.points_per_frame, 41.0, 0.5);
  EXPECT_LT(summary.mean_residual_px, 0.3);
  // 41 markers, few broken tracks.
  EXPECT_GE(summary.markers, 41);
  EXPECT_LE(summary.markers, 45);

  const MarkerTrajectories output = ReadTrc(dir / "results" / "markers.trc");
  const MarkerTrajectories c3d = ReadC3dTrajectories(dir / "results" / "markers.c3d");
  EXPECT_EQ(c3d.num_markers(), output.num_markers());
  EXPECT_EQ(c3d.num_frames, 397);
  const MarkerTrajectories truth = ReadTrc(source / "truth" / "markers.trc");
  // Truth in mm in the file, metres in memory; both Z up.
  const testing::NearestMatch match = testing::MatchByNearest(c3d, truth, 0.01);
  EXPECT_LT(match.rmse_m, 0.0006) << "RMSE " << 1000 * match.rmse_m << " mm";
  EXPECT_GT(match.coverage, 0.995);
  EXPECT_GT(match.matched_share, 0.999);
  RecordProperty("rmse_mm", std::to_string(1000 * match.rmse_m));
  RecordProperty("coverage", std::to_string(match.coverage));
  std::printf("ballet-8cam: RMSE %.3f mm, coverage %.4f, matched %.4f, %d markers, %.0f fps\n",
              1000 * match.rmse_m, match.coverage, match.matched_share, summary.markers,
              summary.frames_per_second);
}

}  // namespace
}  // namespace hamilton
