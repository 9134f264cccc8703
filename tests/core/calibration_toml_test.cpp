#include "core/io/calibration_toml.h"

#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(Histogram, CountsEverySampleInItsBin) {
  const Histogram h = MakeHistogram({1.0, 1.5, 2.0, 2.9, 3.0}, 2);
  ASSERT_EQ(h.edges.size(), 3u);
  EXPECT_DOUBLE_EQ(h.edges[0], 1.0);
  EXPECT_DOUBLE_EQ(h.edges[1], 2.0);
  EXPECT_DOUBLE_EQ(h.edges[2], 3.0);
  // [1, 2) holds 1.0 and 1.5; [2, 3] (closed) holds 2.0, 2.9 and 3.0.
  EXPECT_EQ(h.counts, (std::vector<int>{2, 3}));
  EXPECT_EQ(MakeHistogram({4.0, 4.0}, 5).counts, (std::vector<int>{2}));
  EXPECT_TRUE(MakeHistogram({}, 5).edges.empty());
  EXPECT_THROW(MakeHistogram({1.0}, 0), std::invalid_argument);
}

TEST(CalibrationToml, WandRoundTrip) {
  const std::filesystem::path path = testing::TempDir() / "calibration.toml";
  CalibrationFigures figures;
  figures.method = "wand";
  figures.rms_px = 0.25;
  figures.wand_length_mean_mm = 500.125;
  figures.wand_length_sd_mm = 0.5;
  figures.wand_length_frames = 5;
  figures.wand_length_histogram = MakeHistogram({499.0, 500.0, 500.5, 501.0, 501.0}, 2);
  figures.cameras = {{"cam_1", 800, 0.2, 0.125, "results/wand_coverage_cam_1.png"},
                     {"cam 2", 700, 0.3, 0.25, ""}};
  WriteCalibrationToml(path, figures);
  const CalibrationFigures back = ReadCalibrationToml(path);
  EXPECT_EQ(back.method, "wand");
  EXPECT_EQ(back.rms_px, 0.25);
  EXPECT_EQ(back.wand_length_mean_mm, 500.125);
  EXPECT_EQ(back.wand_length_sd_mm, 0.5);
  EXPECT_EQ(back.wand_length_frames, 5);
  EXPECT_EQ(back.wand_length_histogram.edges, figures.wand_length_histogram.edges);
  EXPECT_EQ(back.wand_length_histogram.counts, (std::vector<int>{1, 4}));
  ASSERT_EQ(back.cameras.size(), 2u);
  EXPECT_EQ(back.cameras[0].coverage_png, "results/wand_coverage_cam_1.png");
  EXPECT_EQ(back.cameras[1].name, "cam 2");
  EXPECT_EQ(back.cameras[1].points_used, 700);
  EXPECT_EQ(back.cameras[1].mean_ray_error_mm, 0.25);
  EXPECT_TRUE(back.cameras[1].coverage_png.empty());
}

TEST(CalibrationToml, BoardHasNoWandFigures) {
  const std::filesystem::path path = testing::TempDir() / "calibration_board.toml";
  CalibrationFigures figures;
  figures.method = "board";
  figures.rms_px = 0.1;
  figures.cameras = {{"cam_1", 1200, 0.1, std::nullopt, "results/board_coverage_cam_1.png"}};
  WriteCalibrationToml(path, figures);
  const CalibrationFigures back = ReadCalibrationToml(path);
  EXPECT_EQ(back.method, "board");
  EXPECT_FALSE(back.wand_length_mean_mm);
  EXPECT_FALSE(back.cameras[0].mean_ray_error_mm);
  figures.method = "laser";
  EXPECT_THROW(WriteCalibrationToml(path, figures), std::invalid_argument);
}

TEST(CalibrationToml, MalformedFileNamesTheKey) {
  const std::filesystem::path path = testing::TempDir() / "calibration_bad.toml";
  std::ofstream(path) << "[calibration]\nmethod = \"wand\"\nrms_px = 0.2\n[wand]\n"
                         "length_frames = 3\nhistogram_edges_mm = [1.0, 2.0]\n"
                         "histogram_counts = [1, 2]\n";
  try {
    ReadCalibrationToml(path);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("histogram_edges_mm"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("calibration_bad.toml"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hamilton
