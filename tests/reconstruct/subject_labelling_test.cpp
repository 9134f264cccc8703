// Two subjects in the volume (reconstruct/subject_labelling.h): each calibrated skeleton labels its
// own markers. End to end on a 2 s two-subject `small` session on the true rig with the true
// skeletons (this tests the labelling, not subject calibration), scored by `hamilton evaluate`.
#include "reconstruct/subject_labelling.h"

#include <filesystem>

#include <gtest/gtest.h>

#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "reconstruct/reconstruct_session.h"
#include "synthetic/evaluation/evaluation.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// A session of `subjects` subjects on the true rig, each subject's true skeleton in place of the
// calibrated one, reconstructed and evaluated.
SessionEvaluation RunSession(int subjects, const fs::path& dir, ReconstructSummary* summary) {
  SyntheticSessionOptions options = SyntheticPreset("small");
  options.seed = 7;
  options.subjects = subjects;
  const SyntheticSession session = GenerateSyntheticSession(options);
  WriteSyntheticSession(session, dir);
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  if (subjects == 1) {
    fs::copy_file(dir / "truth" / "skeleton.toml", dir / "skeleton.toml");
  } else {
    for (const SessionSubject& s : session.config.subjects)
      fs::copy_file(dir / "truth" / s.name / "skeleton.toml", dir / s.skeleton);
  }
  *summary = ReconstructSession(dir);
  return EvaluateSessionDir(dir);
}

TEST(SubjectLabelling, TwoSubjectsEachLabelTheirOwnMarkers) {
  const fs::path dir = testing::TempDir();
  ReconstructSummary summary;
  const SessionEvaluation e = RunSession(2, dir / "two", &summary);
  ASSERT_TRUE(e.reconstruction.has_value());
  ASSERT_EQ(e.subjects.size(), 2u);
  ASSERT_EQ(summary.subject_labelling.subjects.size(), 2u);
  const ReconstructionEvaluation& all = *e.reconstruction;
  std::printf("two subjects: labels %.5f, swaps %d, RMSE %.3f mm, coverage %.4f; contested %d\n",
              all.label_accuracy, all.swaps, all.marker_rmse_mm, all.coverage,
              summary.subject_labelling.contested_tracks);
  EXPECT_TRUE(all.matched_by_name);
  EXPECT_GE(all.label_accuracy, 0.999);
  EXPECT_EQ(all.swaps, 0);
  for (const SubjectEvaluation& s : e.subjects) {
    ASSERT_TRUE(s.reconstruction.has_value()) << s.name;
    std::printf("  %s: labels %.5f, coverage %.4f, RMSE %.3f mm, cross-subject samples %ld\n",
                s.name.c_str(), s.reconstruction->label_accuracy, s.reconstruction->coverage,
                s.reconstruction->marker_rmse_mm, s.cross_subject_samples);
    EXPECT_GE(s.reconstruction->label_accuracy, 0.999) << s.name;
    EXPECT_EQ(s.cross_subject_samples, 0) << s.name;
    EXPECT_GE(s.reconstruction->coverage, 0.99) << s.name;
    EXPECT_GT(s.reconstruction->output_samples, 0) << s.name;
  }
  // The labels carry the prefixes.
  const MarkerTrajectories out = ReadTrc(dir / "two" / "results" / "markers.trc");
  EXPECT_EQ(out.labels.front().rfind("S1:", 0), 0u);
  EXPECT_EQ(out.labels.back().rfind("S2:", 0), 0u);
}

// Without the second subject's skeleton its points are claimed by no one: they stay unlabelled
// (dropped from the labelled output), and subject 1 takes none of them.
TEST(SubjectLabelling, PointsOfASubjectWithoutSkeletonStayUnlabelled) {
  const fs::path dir = testing::TempDir();
  ReconstructSummary summary;
  RunSession(2, dir, &summary);
  fs::remove(dir / "skeleton_S2.toml");
  summary = ReconstructSession(dir);
  const SessionEvaluation e = EvaluateSessionDir(dir);
  ASSERT_EQ(e.subjects.size(), 2u);
  EXPECT_EQ(e.subjects[0].cross_subject_samples, 0);
  EXPECT_GE(e.subjects[0].reconstruction->label_accuracy, 0.999);
  EXPECT_EQ(e.subjects[1].reconstruction->output_samples, 0);
  EXPECT_EQ(summary.subject_labelling.subjects.size(), 1u);
}

// Two subjects claiming the same tracks (the same skeleton twice, so the fits tie and the first
// claim wins; markers alone on their segment go to the subject whose other markers lie nearest,
// the first): every track goes to the first subject with its own label; the second labels the
// take again without them, finds nothing, and nothing is contested any more.
TEST(SubjectLabelling, ContestedTracksGoToOneSubject) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.duration_s = 0.5;
  const SyntheticSession session = GenerateSyntheticSession(options);
  std::vector<std::vector<FramePoint>> frames(session.markers.num_frames);
  std::vector<Track> tracks(session.markers.num_markers());
  for (int m = 0; m < session.markers.num_markers(); ++m) tracks[m].first_frame = 0;
  for (int f = 0; f < session.markers.num_frames; ++f)
    for (int m = 0; m < session.markers.num_markers(); ++m) {
      FramePoint p;
      p.position = session.markers.At(f, m);
      tracks[m].points.push_back(static_cast<int>(frames[f].size()));
      frames[f].push_back(p);
    }
  const Skeleton& skeleton = session.humanoid.skeleton;
  SubjectLabellingSummary summary;
  const std::vector<int> labels = LabelSubjectTracks({{"A", skeleton}, {"B", skeleton}}, frames,
                                                     tracks, options.rate_hz, {}, 1, &summary);
  const int n = static_cast<int>(skeleton.markers.size());
  EXPECT_EQ(summary.relabelled, 1);
  EXPECT_EQ(summary.contested_tracks, 0);
  EXPECT_EQ(summary.unresolved_tracks, 0);
  ASSERT_EQ(summary.subjects.size(), 2u);
  EXPECT_EQ(summary.subjects[1].labelled_tracks, 0);
  for (int t = 0; t < n; ++t) EXPECT_EQ(labels[t], t) << t;
  EXPECT_THROW(LabelSubjectTracks({}, frames, tracks, options.rate_hz, {}), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
