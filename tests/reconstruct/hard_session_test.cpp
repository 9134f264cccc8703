// End to end on a short `hard` session (reflections, spurious blobs, merges as a detector sees
// them, long occlusions, a fast gait): reconstruction on the true rig, scored by `hamilton
// evaluate`, against the bars of issue 10 and against the same take without reflections, merges and
// ghosts.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/io/c3d.h"
#include "core/io/labels_csv.h"
#include "core/io/reconstruction_toml.h"
#include "core/io/text_io.h"
#include "reconstruct/reconstruct_session.h"
#include "synthetic/capture_artifacts.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// 2 s of the hard preset (480 frames at 240 Hz, still 4 long occlusions of up to 1 s).
SyntheticSessionOptions ShortHard(uint64_t seed) {
  SyntheticSessionOptions options = SyntheticPreset("hard");
  options.seed = seed;
  options.duration_s = 2.0;
  return options;
}

ReconstructionEvaluation RunSession(const SyntheticSessionOptions& options, const fs::path& dir,
                                    ReconstructSummary* summary) {
  WriteSyntheticSession(GenerateSyntheticSession(options), dir);
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  // The labelling is given the true skeleton on purpose: this tests reconstruction under hard
  // conditions, not subject calibration (tests/e2e covers the calibrated subject).
  fs::copy_file(dir / "truth" / "skeleton.toml", dir / "skeleton.toml");
  *summary = ReconstructSession(dir);
  const SessionEvaluation evaluation = EvaluateSessionDir(dir);
  EXPECT_TRUE(evaluation.reconstruction.has_value());
  return evaluation.reconstruction.value_or(ReconstructionEvaluation{});
}

// Reflection centroids of one camera's capture by the truth (truth/centroid_kinds, which only the
// test reads).
long TrueReflectionCentroids(const fs::path& kinds_csv) {
  std::ifstream in(kinds_csv);
  std::string line;
  long reflections = 0;
  while (std::getline(in, line)) reflections += line.find(",reflection,") != std::string::npos;
  return reflections;
}

// results/reconstruction.toml says what the summary says, and per camera what the truth holds:
// every camera's reflections masked, their centroids removed (markers crossing a masked spot may
// lose a few more, under 1 % of the camera's centroids).
void ExpectFiguresFileMatchesTruth(const fs::path& dir, const ReconstructSummary& summary,
                                   int reflections_per_camera) {
  const ReconstructionFigures f = ReadReconstructionToml(dir / "results" / "reconstruction.toml");
  EXPECT_EQ(f.ghost_points, summary.ghost_points);
  EXPECT_EQ(f.reflections, summary.reflections.reflections);
  EXPECT_EQ(f.swaps_repaired, summary.swaps_repaired);
  long ghosts = 0, masked = 0;
  for (long g : f.ghosts_per_second) ghosts += g;
  EXPECT_EQ(ghosts, f.ghost_points);
  EXPECT_EQ(f.ghosts_per_second.size(), 2u);  // a 2 s take
  ASSERT_EQ(f.cameras.size(), static_cast<size_t>(summary.cameras));
  for (const CameraReconstructionFigures& c : f.cameras) {
    const long truth =
        TrueReflectionCentroids(dir / "truth" / "centroid_kinds" / (c.name + ".csv"));
    EXPECT_EQ(c.reflections, reflections_per_camera) << c.name;
    EXPECT_GE(c.masked_centroids, truth) << c.name;
    EXPECT_LE(c.masked_centroids - truth, c.centroids / 100) << c.name;
    masked += c.masked_centroids;
  }
  EXPECT_EQ(masked, f.masked_centroids);
}

TEST(HardSession, MeetsTheBarsOfIssue10) {
  ReconstructSummary hard_summary, clean_summary;
  const SyntheticSessionOptions hard = ShortHard(5);
  const fs::path dir = testing::TempDir();
  const ReconstructionEvaluation e = RunSession(hard, dir / "hard", &hard_summary);
  // The same take without reflections, merges and spurious blobs.
  SyntheticSessionOptions clean = hard;
  clean.capture.reflections_per_camera = 0;
  clean.capture.ghosts_per_frame = 0.0;
  clean.capture.merge_overlapping = false;
  clean.capture.merge_distance_px = 0.0;
  const ReconstructionEvaluation c = RunSession(clean, dir / "clean", &clean_summary);
  std::printf(
      "hard: RMSE %.3f mm (clean %.3f), coverage %.4f, labels %.5f, swaps %d (repaired %d), "
      "ghosts %.4f %%; masked %d reflections, dropped %ld ghost points\n",
      e.marker_rmse_mm, c.marker_rmse_mm, e.coverage, e.label_accuracy, e.swaps,
      hard_summary.swaps_repaired, 100.0 * e.ghost_share, hard_summary.reflections.reflections,
      hard_summary.ghost_points);
  EXPECT_GE(e.label_accuracy, 0.999);
  EXPECT_EQ(e.swaps, 0);
  EXPECT_LT(e.ghost_share, 0.002);
  EXPECT_GE(e.coverage, 0.99);
  EXPECT_LE(e.marker_rmse_mm, 1.15 * c.marker_rmse_mm);
  // Every camera's 3 reflections masked (none of the markers stands still).
  const Rig rig = ReadRigToml(dir / "hard" / "rig.toml");
  std::vector<CameraCentroids> centroids;
  for (const Camera& camera : rig.cameras)
    centroids.push_back(
        ReadCentroidCsv(SessionPaths(dir / "hard").capture_csv(camera.name), hard.NumFrames()));
  const std::vector<ReflectionMask> masks =
      FindCaptureReflections(rig, centroids, ReconstructOptions{}.reflections);
  const std::vector<std::vector<Centroid>> reflections = GenerateCaptureReflections(
      rig, hard.capture.reflections_per_camera, hard.capture.reflection_radius_px, hard.seed);
  for (size_t k = 0; k < rig.cameras.size(); ++k)
    for (const Centroid& r : reflections[k]) EXPECT_TRUE(masks[k].Masks(r.pixel)) << k;
  EXPECT_GE(hard_summary.reflections.reflections, 3 * hard.rig.num_cameras);
  EXPECT_EQ(hard_summary.reflections.still_markers, 0);
  EXPECT_GT(hard_summary.ghost_points, 0);
  ExpectFiguresFileMatchesTruth(dir / "hard", hard_summary, 3);
}

TEST(HardSession, LabelsCsvRatesEveryLabelledStretch) {
  ReconstructSummary summary;
  const fs::path dir = testing::TempDir();
  RunSession(ShortHard(6), dir, &summary);
  const std::vector<LabelRecord> labels = ReadLabelsCsv(dir / "results" / "labels.csv");
  ASSERT_EQ(labels.size(), summary.labels.size());
  ASSERT_FALSE(labels.empty());
  int sure = 0;
  for (const LabelRecord& l : labels) {
    EXPECT_TRUE(l.confidence >= 0.0 && l.confidence <= 1.0);
    sure += l.confidence >= 0.5 ? 1 : 0;
  }
  // Right labels: most stretches fit their segment far better than any other label.
  EXPECT_GE(sure, static_cast<int>(0.8 * labels.size()));
  // The truth says which centroids are not markers; estimators never read it.
  EXPECT_TRUE(fs::exists(dir / "truth" / "centroid_kinds" / "cam_01.csv"));
}

// Two labels of the reconstructed output (markers of two segments with two more markers each)
// exchanged for 100 frames: the detector finds the stretch and puts every sample back.
TEST(HardSession, ASwapInTheReconstructedOutputIsRepaired) {
  ReconstructSummary summary;
  const fs::path dir = testing::TempDir();
  RunSession(ShortHard(8), dir, &summary);
  const Skeleton skeleton = ReadSkeletonToml(dir / "skeleton.toml");
  const MarkerTrajectories output = ReadC3dTrajectories(dir / "results" / "markers.c3d");
  std::vector<int> per_segment(skeleton.segments.size(), 0);
  for (const MarkerAttachment& m : skeleton.markers) ++per_segment[m.segment];
  std::vector<int> picked;  // the first marker of the first two segments with three or more
  for (int m = 0; m < static_cast<int>(skeleton.markers.size()) && picked.size() < 2; ++m)
    if (per_segment[skeleton.markers[m].segment] >= 3 &&
        (picked.empty() || skeleton.markers[picked[0]].segment != skeleton.markers[m].segment))
      picked.push_back(m);
  ASSERT_EQ(picked.size(), 2u);
  MarkerTrajectories swapped = output;
  ExchangeColumns(picked[0], picked[1], 200, 299, &swapped);
  const std::vector<SwapRepair> repairs = RepairSwaps(skeleton, {}, &swapped);
  ASSERT_EQ(repairs.size(), 1u);
  EXPECT_EQ(repairs[0].first_frame, 200);
  EXPECT_EQ(repairs[0].last_frame, 299);
  for (int f = 0; f < output.num_frames; ++f)
    for (int m : picked) {
      ASSERT_EQ(swapped.Valid(f, m), output.Valid(f, m)) << f;
      if (output.Valid(f, m)) {
        EXPECT_EQ(swapped.At(f, m), output.At(f, m)) << f;
      }
    }
  // The output as written needed no repair.
  MarkerTrajectories unchanged = output;
  EXPECT_TRUE(RepairSwaps(skeleton, {}, &unchanged).empty());
}

}  // namespace
}  // namespace hamilton
