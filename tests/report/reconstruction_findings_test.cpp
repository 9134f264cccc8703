#include "report/reconstruction_findings.h"

#include <cmath>

#include <gtest/gtest.h>

namespace hamilton::report {
namespace {

ReconstructionFigures Figures() {
  ReconstructionFigures f;
  f.frames = 480;
  f.rate_hz = 240.0;
  f.centroids = 40000;
  f.points_per_frame = 45.0;
  f.mean_views_per_point = 6.5;
  f.mean_residual_px = 0.21;
  f.reflections = 5;
  f.still_markers = 1;
  f.masked_centroids = 2400;
  f.ghost_points = 36;
  f.points_before_start = 0;
  f.tracks = 50;
  f.labelled = true;
  f.labelled_tracks = 46;
  f.labelled_share = 0.999;
  f.labelled_stretches = 48;
  f.swaps_repaired = 1;
  f.markers = 45;
  f.coverage = 0.9995;
  f.cameras_moved = 1;
  f.seconds = 0.5;
  f.cameras = {{"cam_01", 20000, 3, 1500}, {"cam_02", 20000, 2, 900}};
  f.ghosts_per_second = {30, 6};
  return f;
}

std::string Value(const Table& t, const std::string& finding) {
  for (const auto& row : t.rows)
    if (row[0] == finding) return row[1];
  return "(absent)";
}

TEST(ReconstructionFindings, TableSaysWhatWasMaskedDroppedAndRepaired) {
  const Table t = FindingsTable(Figures());
  ASSERT_EQ(t.columns.size(), 2u);
  EXPECT_EQ(Value(t, "static reflections masked"), "5 spots, 2400 centroids; 1 still markers kept");
  // 36 ghosts of the 21,600 points kept plus the 36 dropped.
  EXPECT_EQ(Value(t, "ghost points dropped"), "36 (0.166 %)");
  EXPECT_EQ(Value(t, "swaps repaired"), "1");
  EXPECT_EQ(Value(t, "markers written"), "45 (99.95 % of the samples present)");
  EXPECT_EQ(Value(t, "time"), "0.500 s (960 frames per second)");
  ReconstructionFigures unlabelled = Figures();
  unlabelled.labelled = false;
  EXPECT_EQ(Value(FindingsTable(unlabelled), "swaps repaired"), "(absent)");
}

TEST(ReconstructionFindings, OneRowPerCameraWithTheMaskedShare) {
  const Table t = CameraFindingsTable(Figures());
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"cam_01", "20000", "3", "1500 (7.500 %)"}));
  EXPECT_EQ(t.rows[1][3], "900 (4.500 %)");
}

TEST(ReconstructionFindings, GhostChartHasABarPerSecond) {
  const Chart c = GhostChart(Figures());
  EXPECT_TRUE(c.bars);
  ASSERT_EQ(c.series.size(), 1u);
  EXPECT_EQ(c.time_s, (std::vector<float>{0.5f, 1.5f}));
  EXPECT_EQ(c.series[0], (std::vector<float>{30.0f, 6.0f}));
}

TEST(ReconstructionFindings, RigChangeShowsTheTurnAgainstRigToml) {
  Rig rig;
  rig.cameras.resize(1);
  rig.cameras[0].name = "cam_03";
  rig.cameras[0].cam_from_world.translation = Eigen::Vector3d(0.0, 0.0, 4.0);
  RigChange change;
  change.camera = "cam_03";
  change.from_frame = 240;
  // Turned 0.1 deg about the camera's y axis about its own centre, which stays put.
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(0.1 * M_PI / 180.0, Eigen::Vector3d::UnitY()));
  change.cam_from_world = Rigid3d(turn, turn * rig.cameras[0].cam_from_world.translation);
  RigChange unknown = change;
  unknown.camera = "cam_09";
  const Table t = RigChangesTable({change, unknown}, rig, 240.0);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"cam_03", "240", "1.000 s", "0.1000 deg",
                                                 "0.00 mm", "kept"}));
  EXPECT_EQ(t.rows[1][3], "-");
}

TEST(ReconstructionFindings, RigChangeShowsAResolvedFocalLengthAgainstRigToml) {
  Rig rig;
  rig.cameras.resize(1);
  rig.cameras[0].name = "cam_03";
  rig.cameras[0].intrinsics[kFx] = 1200.0;
  rig.cameras[0].intrinsics[kFy] = 1200.0;
  RigChange change;
  change.camera = "cam_03";
  change.lens = LensParameters{};
  change.lens->intrinsics = rig.cameras[0].intrinsics;
  change.lens->intrinsics[kFx] = 1206.0;  // a lens knocked: 0.5 % longer
  RigChange unknown = change;
  unknown.camera = "cam_09";
  const Table t = RigChangesTable({change, unknown}, rig, 240.0);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[0][5], "+0.500 %");
  EXPECT_EQ(t.rows[1][5], "-");
}

TEST(ReconstructionFindings, NoteCountsReflectionsGhostsSwapsAndMoves) {
  EXPECT_EQ(FindingsNote(Figures()),
            "Reflections: 5 static spots masked (2400 centroids); ghosts: 36 points dropped; 1 "
            "swaps repaired; 1 cameras moved.");
}

}  // namespace
}  // namespace hamilton::report
