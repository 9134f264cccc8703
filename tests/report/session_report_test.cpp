#include "report/session_report.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/reconstruction_toml.h"
#include "core/io/rig_changes_toml.h"
#include "core/io/text_io.h"
#include "report/report_html.h"
#include "tests/report/report_testing.h"
#include "tests/testing.h"

namespace hamilton::report {
namespace {

namespace fs = std::filesystem;

void WriteText(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

const Section& Find(const Report& report, const std::string& id) {
  for (const Section& s : report.sections)
    if (s.id == id) return s;
  throw std::runtime_error("no section " + id);
}

TEST(CollectSessionReport, HasOneSectionPerStageInOrder) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  const Report report = CollectSessionReport(dir);
  std::vector<std::string> ids;
  for (const Section& s : report.sections) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"session", "calibration", "reconstruction", "solve",
                                           "truth"}));
  EXPECT_EQ(report.title, "Hamilton report: report_test");
}

TEST(CollectSessionReport, TablesTheCamerasOfTheRig) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  const Report report = CollectSessionReport(dir);
  const Section& calibration = Find(report, "calibration");
  ASSERT_EQ(calibration.tables.size(), 1u);
  const Table& cameras = calibration.tables[0];
  ASSERT_EQ(cameras.rows.size(), 2u);
  EXPECT_EQ(cameras.rows[0][0], "cam_01");
  EXPECT_EQ(cameras.rows[0][1], "1280 x 1024");
  EXPECT_EQ(cameras.rows[0][2], "1000.00");
  EXPECT_EQ(cameras.rows[0][6], "-0.1, 0.01, 0, 0, 0");
  EXPECT_EQ(cameras.rows[0][7], "0.000, -4.000, 1.000");
  EXPECT_NE(calibration.notes[0].find("0.2500 px"), std::string::npos);
}

TEST(CollectSessionReport, ShowsGapsFillsAndResidualsOfTheMarkers) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  const Report report = CollectSessionReport(dir);
  const Section& reconstruction = Find(report, "reconstruction");
  ASSERT_EQ(reconstruction.grids.size(), 1u);
  EXPECT_EQ(reconstruction.grids[0].markers.size(), 5u);
  ASSERT_EQ(reconstruction.charts.size(), 2u);  // residual, then rays per marker
  EXPECT_EQ(reconstruction.charts[1].unit, "cameras");
  const Table& markers = reconstruction.tables[0];
  EXPECT_EQ(markers.rows[1], (std::vector<std::string>{"THI", "80.0", "0.0", "1", "10", "0.500"}));
  EXPECT_EQ(markers.rows[2][2], "10.0");  // SHA filled 5 of 50 frames
  // The 3D scene: every frame, markers coloured by segment, the skeleton and the cameras.
  EXPECT_EQ(report.scene.num_frames, testing::kReportFrames);
  EXPECT_EQ(report.scene.marker_segments, (std::vector<int>{0, 1, 2, 2, -1}));
  EXPECT_EQ(report.scene.segment_positions.size(), testing::kReportFrames * 3u * 3u);
  EXPECT_EQ(report.scene.cameras.size(), 2u);
}

TEST(CollectSessionReport, ChartsJointAnglesAndTheSolveResidual) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  const Report report = CollectSessionReport(dir);
  const Section& solve = Find(report, "solve");
  ASSERT_EQ(solve.charts.size(), 4u);  // pelvis, thigh, shank, then the marker residual
  EXPECT_EQ(solve.charts[1].title, "thigh");
  EXPECT_EQ(solve.charts[3].title, "Solve marker residual per marker");
  EXPECT_NEAR(solve.charts[1].series[0].back(), 30.0 * 49 / 50, 1e-4);
}

TEST(CollectSessionReport, PrefersTheModelAnglesOfAnglesCsv) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  WriteText(dir / "results" / "angles.csv",
            "frame,time_s,LKneeAngles_x,LKneeAngles_y,LKneeAngles_z\n0,0,10,1,2\n1,0.01,,,\n");
  const Report report = CollectSessionReport(dir);
  const Section& solve = Find(report, "solve");
  EXPECT_EQ(solve.charts[0].title, "LKneeAngles");
  EXPECT_EQ(solve.charts.size(), 2u);
}

TEST(CollectSessionReport, SaysWhichInputsAreMissing) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir, {false, false, false, false});
  const Report report = CollectSessionReport(dir);
  EXPECT_NE(Find(report, "calibration").notes[0].find("No rig.toml"), std::string::npos);
  EXPECT_NE(Find(report, "reconstruction").notes[0].find("No results/markers.c3d"),
            std::string::npos);
  EXPECT_NE(Find(report, "solve").notes[0].find("No skeleton.toml"), std::string::npos);
  EXPECT_NE(Find(report, "truth").notes[0].find("No truth/"), std::string::npos);
  EXPECT_NE(Find(report, "session").notes[0].find("No results/timing.toml"), std::string::npos);
  EXPECT_EQ(report.scene.num_frames, 0);
}

TEST(CollectSessionReport, ShowsTimingAndTheEvaluationWhenGiven) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  WriteText(dir / "results" / "timing.toml", "[timing]\nreconstruct_s = 0.25\nframes = 50\n");
  fs::create_directories(dir / "truth");
  ReportOptions options;
  options.evaluation_json = R"({"solve":{"joint_angle_rmse_deg":0.5}})";
  const Report report = CollectSessionReport(dir, options);
  const Table& timing = Find(report, "session").tables.back();
  ASSERT_EQ(timing.rows.size(), 2u);  // key order
  EXPECT_EQ(timing.rows[0], (std::vector<std::string>{"frames", "50"}));
  EXPECT_EQ(timing.rows[1], (std::vector<std::string>{"reconstruct_s", "0.25"}));
  EXPECT_EQ(Find(report, "truth").json, options.evaluation_json);
}

TEST(CollectSessionReport, ChartsTheErrorsAgainstTruthPerFrame) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  fs::create_directories(dir / "truth");
  ReportOptions options;
  options.evaluation_json = R"({"solve":{"joint_angle_rmse_deg":0.5}})";
  options.truth_marker_error_mm.assign(testing::kReportFrames, 0.25f);
  options.truth_joint_angle_error_deg.assign(testing::kReportFrames, 1.5f);
  options.truth_joint_angle_error_deg[3] = NAN;
  const Report report = CollectSessionReport(dir, options);
  const Section& truth = Find(report, "truth");
  ASSERT_EQ(truth.charts.size(), 2u);
  EXPECT_EQ(truth.charts[0].unit, "mm");
  EXPECT_EQ(truth.charts[0].series[0].size(), static_cast<size_t>(testing::kReportFrames));
  EXPECT_EQ(truth.charts[0].series[0][10], 0.25f);
  EXPECT_EQ(truth.charts[1].unit, "deg");
  EXPECT_TRUE(std::isnan(truth.charts[1].series[0][3]));
  EXPECT_EQ(truth.charts[1].series[0][4], 1.5f);
}

TEST(CollectSessionReport, ReadsFillsCsvAndCalibrationToml) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  WriteText(dir / "results" / "fills.csv",
            "marker,first_frame,last_frame,method\nSHA,30,34,rigid\n");
  WriteText(dir / "results" / "calibration.toml",
            "[calibration]\nmethod = \"board\"\nrms_px = 0.25\n[[camera]]\nname = \"cam_01\"\n"
            "points_used = 1200\nrms_px = 0.2\n");
  const Report report = CollectSessionReport(dir);
  const StatusGrid& grid = Find(report, "reconstruction").grids[0];
  EXPECT_EQ(grid.fill_methods, (std::vector<std::string>{"rigid"}));
  EXPECT_EQ(grid.codes[2 * grid.bins + 32 / grid.frames_per_bin], kStatusFilledBy);
  const Section& calibration = Find(report, "calibration");
  ASSERT_EQ(calibration.tables.size(), 2u);
  EXPECT_EQ(calibration.tables[1].rows[0][1], "1200");
}

TEST(CollectSessionReport, TablesTheLabelConfidenceOfLabelsCsv) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  EXPECT_EQ(Find(CollectSessionReport(dir), "reconstruction").tables.size(), 1u);
  WriteText(dir / "results" / "labels.csv",
            "marker,first_frame,last_frame,confidence,flags\nSHA,0,49,0.9,\n"
            "THI,0,49,0.2,swap_repaired\n");
  const Report report = CollectSessionReport(dir);
  const Section& section = Find(report, "reconstruction");
  ASSERT_EQ(section.tables.size(), 2u);
  EXPECT_EQ(section.tables[1].rows[0][0], "THI");
  EXPECT_EQ(section.tables[1].rows[0][4], "swap_repaired");
  bool noted = false;
  for (const std::string& note : section.notes)
    noted |= note.find("2 labelled stretches of 2 markers; 1 below 0.5") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(CollectSessionReport, ShowsReflectionsGhostsAndCamerasThatMoved) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  ReconstructionFigures figures;
  figures.frames = 50;
  figures.rate_hz = 100.0;
  figures.reflections = 4;
  figures.masked_centroids = 180;
  figures.ghost_points = 7;
  figures.cameras = {{"cam_01", 400, 3, 140}, {"cam_02", 400, 1, 40}};
  figures.ghosts_per_second = {7, 0};
  WriteReconstructionToml(dir / "results" / "reconstruction.toml", figures);
  RigChange change;
  change.camera = "cam_02";
  change.from_frame = 25;
  change.cam_from_world = ReadRigToml(dir / "rig.toml").cameras[1].cam_from_world;
  WriteRigChangesToml(dir / "results" / "rig_changes.toml", {change});
  const Report report = CollectSessionReport(dir);
  const Section& section = Find(report, "reconstruction");
  ASSERT_EQ(section.tables.size(), 4u);
  EXPECT_EQ(section.tables[2].rows[0][2], "3");  // cam_01's reflection spots
  EXPECT_EQ(section.tables[3].rows[0][0], "cam_02");
  EXPECT_EQ(section.tables[3].rows[0][3], "0.0000 deg");
  bool charted = false;
  for (const Chart& chart : section.charts) charted |= chart.title.find("Ghost") == 0;
  EXPECT_TRUE(charted);
  bool noted = false;
  for (const std::string& note : section.notes)
    noted |= note.find("4 static spots masked (180 centroids); ghosts: 7") != std::string::npos;
  EXPECT_TRUE(noted);
}

// The page of the test session (50 frames) with the given budgets, written with a stand-in
// script.
std::string Page(const fs::path& dir, int scene_max_frames, int chart_points) {
  const fs::path web = dir / "web";
  fs::create_directories(web);
  std::ofstream(web / "report.js") << "main();";
  std::ofstream(web / "report.css") << "body{}";
  ReportOptions options;
  options.take.scene_max_frames = scene_max_frames;
  options.take.chart_points = chart_points;
  WriteReportHtml(dir / "index.html", CollectSessionReport(dir, options), web);
  return ReadFileToString(dir / "index.html");
}

TEST(CollectSessionReport, ATakeWithinTheBudgetsGivesTheSamePageWhateverTheBudgets) {
  const fs::path dir = testing::TempDir();
  testing::WriteReportSession(dir);
  const std::string page = Page(dir, testing::kReportFrames, testing::kReportFrames);
  EXPECT_EQ(Page(dir, 14400, 2000), page);
  EXPECT_EQ(page.find("frame_step"), std::string::npos);
  EXPECT_EQ(page.find("drawn as its minimum and maximum"), std::string::npos);
  // One frame fewer in each budget: the 3D view shows every 2nd frame and the charts are
  // envelopes, and the page says both.
  const std::string decimated = Page(dir, testing::kReportFrames - 1, testing::kReportFrames - 1);
  EXPECT_NE(decimated.find(R"("rate_hz":50,"num_frames":25,"frame_step":2,"take_frames":50,)"
                           R"("take_rate_hz":100)"),
            std::string::npos);
  EXPECT_NE(decimated.find("each span of 3 frames (0.03 s) is drawn as its minimum and maximum"),
            std::string::npos);
}

TEST(CollectSessionReport, RefusesAFolderWithoutSessionToml) {
  EXPECT_THROW(CollectSessionReport(testing::TempDir()), InputError);
}

TEST(ReportOptions, CheckNamesTheBadOption) {
  ReportOptions options;
  EXPECT_EQ(options.Check(), "");
  options.take.chart_points = 2;
  EXPECT_NE(options.Check().find("chart_points"), std::string::npos);
}

}  // namespace
}  // namespace hamilton::report
