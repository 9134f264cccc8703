#include "core/io/reconstruction_toml.h"

#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

ReconstructionFigures Example() {
  ReconstructionFigures f;
  f.frames = 480;
  f.rate_hz = 240.0;
  f.centroids = 123456;
  f.points_per_frame = 44.75;
  f.mean_views_per_point = 5.125;
  f.mean_residual_px = 0.1875;
  f.reflections = 24;
  f.still_markers = 1;
  f.masked_centroids = 11000;
  f.ghost_points = 3;
  f.points_before_start = 12;
  f.tracks = 60;
  f.labelled = true;
  f.labelled_tracks = 47;
  f.labelled_share = 0.9990234375;
  f.labelled_stretches = 50;
  f.swaps_repaired = 2;
  f.markers = 45;
  f.coverage = 0.9995;
  f.gaps_filled = 4;
  f.samples_filled = 96;
  f.cameras_moved = 1;
  f.seconds = 0.25;
  f.cameras = {{"cam_01", 60000, 3, 5000}, {"cam 02", 63456, 0, 0}};
  f.ghosts_per_second = {2, 1};
  return f;
}

TEST(ReconstructionToml, RoundTripsEveryFigure) {
  const std::filesystem::path path = testing::TempDir() / "reconstruction.toml";
  const ReconstructionFigures f = Example();
  WriteReconstructionToml(path, f);
  const ReconstructionFigures back = ReadReconstructionToml(path);
  EXPECT_EQ(back.frames, 480);
  EXPECT_EQ(back.rate_hz, 240.0);
  EXPECT_EQ(back.centroids, 123456);
  EXPECT_EQ(back.points_per_frame, 44.75);
  EXPECT_EQ(back.mean_views_per_point, 5.125);
  EXPECT_EQ(back.mean_residual_px, 0.1875);
  EXPECT_EQ(back.reflections, 24);
  EXPECT_EQ(back.still_markers, 1);
  EXPECT_EQ(back.masked_centroids, 11000);
  EXPECT_EQ(back.ghost_points, 3);
  EXPECT_EQ(back.points_before_start, 12);
  EXPECT_EQ(back.tracks, 60);
  EXPECT_TRUE(back.labelled);
  EXPECT_EQ(back.labelled_tracks, 47);
  EXPECT_EQ(back.labelled_share, 0.9990234375);
  EXPECT_EQ(back.labelled_stretches, 50);
  EXPECT_EQ(back.swaps_repaired, 2);
  EXPECT_EQ(back.markers, 45);
  EXPECT_EQ(back.coverage, 0.9995);
  EXPECT_EQ(back.gaps_filled, 4);
  EXPECT_EQ(back.samples_filled, 96);
  EXPECT_EQ(back.cameras_moved, 1);
  EXPECT_EQ(back.seconds, 0.25);
  ASSERT_EQ(back.cameras.size(), 2u);
  EXPECT_EQ(back.cameras[0].name, "cam_01");
  EXPECT_EQ(back.cameras[0].reflections, 3);
  EXPECT_EQ(back.cameras[0].masked_centroids, 5000);
  EXPECT_EQ(back.cameras[1].name, "cam 02");
  EXPECT_EQ(back.cameras[1].centroids, 63456);
  EXPECT_EQ(back.ghosts_per_second, (std::vector<long>{2, 1}));
}

TEST(ReconstructionToml, RefusesFiguresThatCannotBe) {
  const std::filesystem::path path = testing::TempDir() / "reconstruction_refused.toml";
  ReconstructionFigures f = Example();
  f.coverage = 1.5;
  EXPECT_THROW(WriteReconstructionToml(path, f), std::invalid_argument);
  f = Example();
  f.ghost_points = -1;
  EXPECT_THROW(WriteReconstructionToml(path, f), std::invalid_argument);
  f = Example();
  f.cameras[1].name.clear();
  EXPECT_THROW(WriteReconstructionToml(path, f), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(ReconstructionToml, MalformedFileNamesTheFileAndKey) {
  const std::filesystem::path path = testing::TempDir() / "reconstruction_bad.toml";
  WriteReconstructionToml(path, Example());
  std::string text;
  {
    std::ifstream in(path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t at = text.find("ghost_points = 3");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 16, "ghost_points = -3");
  std::ofstream(path) << text;
  try {
    ReadReconstructionToml(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ghost_points"), std::string::npos) << what;
    EXPECT_NE(what.find("reconstruction_bad.toml"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hamilton
