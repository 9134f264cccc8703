// The `hard` preset with two subjects in the volume (docs/hard_conditions.md,
// docs/two_subjects.md): reflections, spurious blobs, merges as a detector sees them (markers of
// the two bodies merge too), long occlusions and the fast gait, each subject labelled by its own
// skeleton. End to end on 2 s on the true rig with the true skeletons (this tests reconstruction
// and labelling, not calibration), scored by `hamilton evaluate` against the bars of issue 10,
// the marker RMSE against the same take without reflections, merges and spurious blobs.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "reconstruct/reconstruct_session.h"
#include "synthetic/capture_artifacts.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/random.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

constexpr uint64_t kSeed = 7;

// 2 s of the hard preset with two subjects (480 frames at 240 Hz, 4 long occlusions of up to 1 s).
SyntheticSessionOptions ShortHardTwo() {
  SyntheticSessionOptions options = SyntheticPreset("hard");
  options.seed = kSeed;
  options.duration_s = 2.0;
  options.subjects = 2;
  return options;
}

SyntheticSessionOptions Clean(SyntheticSessionOptions options) {
  options.capture.reflections_per_camera = 0;
  options.capture.ghosts_per_frame = 0.0;
  options.capture.merge_overlapping = false;
  options.capture.merge_distance_px = 0.0;
  return options;
}

// The session written to `dir` with the true rig and each subject's true skeleton,
// reconstructed and evaluated.
SessionEvaluation RunSession(const SyntheticSessionOptions& options, const fs::path& dir) {
  const SyntheticSession session = GenerateSyntheticSession(options);
  WriteSyntheticSession(session, dir);
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  for (const SessionSubject& s : session.config.subjects)
    fs::copy_file(dir / "truth" / s.name / "skeleton.toml", dir / s.skeleton);
  ReconstructSession(dir);
  return EvaluateSessionDir(dir);
}

// Rows of kind `kind` in one camera's truth/centroid_kinds file (only the test reads the truth).
long CentroidsOfKind(const fs::path& kinds_csv, const std::string& kind) {
  std::ifstream in(kinds_csv);
  std::string line;
  long count = 0;
  while (std::getline(in, line)) count += line.find("," + kind + ",") != std::string::npos;
  return count;
}

void ExpectBars(const ReconstructionEvaluation& e, const ReconstructionEvaluation& clean,
                const std::string& what) {
  std::printf(
      "%s: labels %.5f, swaps %d, ghosts %.4f %%, coverage %.5f, RMSE %.3f mm (clean %.3f, "
      "%.3f x)\n",
      what.c_str(), e.label_accuracy, e.swaps, 100.0 * e.ghost_share, e.coverage, e.marker_rmse_mm,
      clean.marker_rmse_mm, e.marker_rmse_mm / clean.marker_rmse_mm);
  EXPECT_GT(e.output_samples, 0) << what;
  EXPECT_GE(e.label_accuracy, 0.999) << what;
  EXPECT_EQ(e.swaps, 0) << what;
  EXPECT_LT(e.ghost_share, 0.002) << what;
  EXPECT_GE(e.coverage, 0.99) << what;
  EXPECT_LE(e.marker_rmse_mm, 1.15 * clean.marker_rmse_mm) << what;
}

TEST(HardTwoSubjects, MeetTheBarsOfIssue10) {
  const SyntheticSessionOptions hard = ShortHardTwo();
  const fs::path dir = testing::TempDir();
  const SessionEvaluation e = RunSession(hard, dir / "hard");
  const SessionEvaluation c = RunSession(Clean(hard), dir / "clean");
  ASSERT_TRUE(e.reconstruction && c.reconstruction);
  ASSERT_EQ(e.subjects.size(), 2u);
  ASSERT_EQ(c.subjects.size(), 2u);
  EXPECT_TRUE(e.reconstruction->matched_by_name);
  ExpectBars(*e.reconstruction, *c.reconstruction, "both");
  for (size_t k = 0; k < e.subjects.size(); ++k) {
    const SubjectEvaluation& s = e.subjects[k];
    ASSERT_TRUE(s.reconstruction && c.subjects[k].reconstruction) << s.name;
    ExpectBars(*s.reconstruction, *c.subjects[k].reconstruction, s.name);
    EXPECT_EQ(s.cross_subject_samples, 0) << s.name;
  }
}

// The take is as hard as the bars claim: every camera holds reflections, spurious blobs and
// merged centroids, and the preset's long occlusions fall inside the take (the schedule the
// generator draws from the seed's stream over both subjects' markers, recomputed here; with this
// seed all four hide S1's markers).
TEST(HardTwoSubjects, TheTakeHoldsEveryHardCondition) {
  const SyntheticSessionOptions hard = ShortHardTwo();
  const fs::path dir = testing::TempDir();
  const SyntheticSession session = GenerateSyntheticSession(hard);
  WriteSyntheticSession(session, dir);
  for (const fs::directory_entry& kinds :
       fs::directory_iterator(dir / "truth" / "centroid_kinds")) {
    EXPECT_GT(CentroidsOfKind(kinds.path(), "reflection"), 0) << kinds.path();
    EXPECT_GT(CentroidsOfKind(kinds.path(), "ghost"), 0) << kinds.path();
    EXPECT_GT(CentroidsOfKind(kinds.path(), "merged"), 0) << kinds.path();
  }
  // The capture's marker columns: S1's, then S2's.
  const int per_subject = static_cast<int>(session.humanoid.skeleton.markers.size());
  ASSERT_EQ(session.more_subjects.size(), 1u);
  ASSERT_EQ(session.more_subjects[0].humanoid.skeleton.markers.size(),
            static_cast<size_t>(per_subject));
  Rng rng = Rng::Stream(hard.seed, "capture_long_occlusions");
  const std::vector<LongOcclusion> occlusions =
      ScheduleLongOcclusions(hard.capture.long_occlusions, hard.capture.long_occlusion_min_frames,
                             hard.capture.long_occlusion_max_frames, 2 * per_subject,
                             hard.rig.num_cameras, hard.NumFrames(), &rng);
  int of_subject[2] = {0, 0};
  for (const LongOcclusion& o : occlusions) ++of_subject[o.marker / per_subject];
  EXPECT_EQ(of_subject[0] + of_subject[1], hard.capture.long_occlusions);
  EXPECT_GT(hard.capture.long_occlusions, 0);
}

}  // namespace
}  // namespace hamilton
