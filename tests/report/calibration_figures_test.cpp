#include "report/calibration_figures.h"

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/calibration_toml.h"
#include "tests/report/report_testing.h"
#include "tests/testing.h"

namespace hamilton::report {
namespace {

namespace fs = std::filesystem;

CalibrationFigures WandFigures() {
  CalibrationFigures figures;
  figures.method = "wand";
  figures.rms_px = 0.21;
  figures.wand_length_mean_mm = 500.1;
  figures.wand_length_sd_mm = 0.4;
  figures.wand_length_frames = 4;
  figures.wand_length_histogram = MakeHistogram({499.0, 500.0, 500.0, 501.0}, 2);
  figures.cameras = {{"cam_01", 900, 0.2, 0.15, "results/wand_coverage_cam_01.png"},
                     {"cam_02", 800, 0.22, 0.18, "results/wand_coverage_cam_02.png"}};
  return figures;
}

TEST(AddCalibrationFigures, TablesChartsTheWandAndInlinesTheCoverage) {
  const fs::path dir = testing::TempDir();
  fs::create_directories(dir / "results");
  WriteCalibrationToml(dir / "results" / "calibration.toml", WandFigures());
  const cv::Mat image(4, 6, CV_8UC1, cv::Scalar(255));
  ASSERT_TRUE(cv::imwrite((dir / "results" / "wand_coverage_cam_01.png").string(), image));
  const Rig rig = testing::ReportRig();
  Section section;
  AddCalibrationFigures(dir, &rig, &section);
  ASSERT_EQ(section.tables.size(), 1u);
  const Table& table = section.tables[0];
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[0], (std::vector<std::string>{"cam_01", "900", "0.2000", "0.150", "1000.00",
                                                     "1000.00", "-0.1, 0.01, 0, 0, 0"}));
  ASSERT_EQ(section.charts.size(), 1u);
  const Chart& histogram = section.charts[0];
  EXPECT_TRUE(histogram.bars);
  EXPECT_EQ(histogram.x_unit, "mm");
  EXPECT_EQ(histogram.time_s, (std::vector<float>{499.5f, 500.5f}));
  EXPECT_EQ(histogram.series[0], (std::vector<float>{1.0f, 3.0f}));
  // cam_01's picture is inlined; cam_02's is missing, which a note says.
  ASSERT_EQ(section.images.size(), 1u);
  EXPECT_EQ(section.images[0].png_base64.substr(0, 8), "iVBORw0K");  // "\x89PNG\r\n\x1a\n"
  bool missing_noted = false;
  for (const std::string& note : section.notes)
    missing_noted |= note.find("wand_coverage_cam_02.png is missing") != std::string::npos;
  EXPECT_TRUE(missing_noted);
}

TEST(AddCalibrationFigures, SaysWhenThereIsNoCalibrationToml) {
  Section section;
  AddCalibrationFigures(testing::TempDir(), nullptr, &section);
  ASSERT_EQ(section.notes.size(), 1u);
  EXPECT_NE(section.notes[0].find("No results/calibration.toml"), std::string::npos);
  EXPECT_TRUE(section.tables.empty());
}

}  // namespace
}  // namespace hamilton::report
