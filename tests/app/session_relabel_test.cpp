// Labelling from the solved pose in a session (app/session_relabel.h), on a synthetic walk whose
// markers are hidden and come back as reconstruct leaves them: exchanged, or as unlabelled
// tracks beside a spurious one, or a whole foot back unlabelled (assigned as a group about its
// joint). With two subjects, each subject's skeleton labels its own points.
#include "app/session_relabel.h"

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/c3d.h"
#include "core/io/labels_csv.h"
#include "core/io/text_io.h"
#include "tests/solve/model_fill_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::LabelIndex;

constexpr int kFrames = 240;  // 2 s at 120 Hz
constexpr int kHiddenFrom = 60, kBackAt = 180;

void Hide(MarkerTrajectories* t, int m, int first, int last) {
  for (int f = first; f <= last; ++f) t->Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f);
}

// The take as reconstruct leaves it: `markers` with `hidden` columns missing from kHiddenFrom on,
// the returning samples (kBackAt..) in `unlabelled` (in reverse order), and labels.csv.
struct Take {
  MarkerTrajectories markers, unlabelled;
  std::vector<LabelRecord> labels;
};

Take HideAndReturn(const MarkerTrajectories& measured, const std::vector<int>& hidden) {
  Take take{measured, {}, {}};
  take.unlabelled.rate_hz = measured.rate_hz;
  for (size_t i = 0; i < hidden.size(); ++i)
    take.unlabelled.labels.push_back("U" + std::to_string(i));
  take.unlabelled.Resize(kFrames);
  for (size_t i = 0; i < hidden.size(); ++i) {
    const int m = hidden[hidden.size() - 1 - i];
    for (int f = kBackAt; f < kFrames; ++f)
      take.unlabelled.Set(f, static_cast<int>(i), measured.At(f, m), 0.0005f, 3);
    Hide(&take.markers, m, kHiddenFrom, kFrames - 1);
  }
  for (int m = 0; m < measured.num_markers(); ++m) {
    const bool is_hidden = std::find(hidden.begin(), hidden.end(), m) != hidden.end();
    take.labels.push_back(
        {measured.labels[m], 0, is_hidden ? kHiddenFrom - 1 : kFrames - 1, 0.9, {}});
  }
  return take;
}

void WriteTake(const fs::path& dir, const SessionConfig& session, const Take& take) {
  fs::create_directories(dir / "results");
  WriteSessionToml(dir / "session.toml", session);
  WriteC3dTrajectories(dir / "results" / "markers.c3d", take.markers);
  WriteC3dTrajectories(dir / "results" / "unlabelled.c3d", take.unlabelled);
  WriteLabelsCsv(dir / "results" / "labels.csv", take.labels);
}

SessionConfig Session() {
  SessionConfig session;
  session.name = "relabel";
  session.rate_hz = 120.0;
  session.frames = kFrames;
  session.cameras = {"cam_01", "cam_02"};
  return session;
}

// The returning samples of `label` in the rewritten markers are the measured ones.
void ExpectReturned(const MarkerTrajectories& out, const MarkerTrajectories& measured,
                    const std::string& label) {
  const int m = LabelIndex(out, label), t = LabelIndex(measured, label);
  ASSERT_GE(m, 0) << label;
  for (int f = kBackAt; f < kFrames; ++f) {
    ASSERT_TRUE(out.Valid(f, m)) << label << " frame " << f;
    EXPECT_LT((out.At(f, m) - measured.At(f, t)).norm(), 1e-5) << label << " frame " << f;
  }
  EXPECT_FALSE(out.Valid(kBackAt - 1, m)) << label;  // no fill asked for
}

// The right forearm hidden for a second (frames 60..179), as on the hard preset with segment
// occlusions: its two wrist markers come back labelled but exchanged (the rigidity test cannot
// see it with the forearm marker missing), the forearm marker comes back unlabelled, and a
// spurious track runs 7 cm from it. The exchange test puts the wrists right, the forearm marker
// takes its label from the pose they pin, the spurious track takes none.
TEST(SessionRelabel, ReturningForearmPutRightGhostNotTaken) {
  const testing::SyntheticWalk walk = testing::MakeSyntheticWalk(kFrames, 120.0, 0.0005, 11);
  const int frm = LabelIndex(walk.measured, "RFRM"), wra = LabelIndex(walk.measured, "RWRA"),
            wrb = LabelIndex(walk.measured, "RWRB");
  Take take = HideAndReturn(walk.measured, {frm, wra, wrb});
  for (int f = kBackAt; f < kFrames; ++f) {  // the wrists back, exchanged
    take.markers.Set(f, wra, walk.measured.At(f, wrb), 0.0005f, 3);
    take.markers.Set(f, wrb, walk.measured.At(f, wra), 0.0005f, 3);
  }
  take.labels.push_back({"RWRA", kBackAt, kFrames - 1, 0.99, {}});
  take.labels.push_back({"RWRB", kBackAt, kFrames - 1, 0.99, {}});
  // Unlabelled: RFRM (U001) and the spurious track (U002).
  MarkerTrajectories unlabelled;
  unlabelled.rate_hz = 120.0;
  unlabelled.labels = {"U001", "U002"};
  unlabelled.Resize(kFrames);
  for (int f = kBackAt; f < kFrames; ++f) {
    unlabelled.Set(f, 0, walk.measured.At(f, frm), 0.0005f, 3);
    unlabelled.Set(f, 1, walk.truth.At(f, frm) + Eigen::Vector3d(0, 0, 0.07), 0.0005f, 3);
  }
  take.unlabelled = unlabelled;
  const fs::path dir = testing::TempDir();
  WriteTake(dir, Session(), take);
  WriteSkeletonToml(dir / "skeleton.toml", walk.humanoid.skeleton);

  const SessionRelabelSummary s = RelabelSessionFromModel(dir, {});
  EXPECT_EQ(s.subjects, 1);
  EXPECT_EQ(s.solved_frames, kFrames);
  EXPECT_EQ(s.swaps_repaired, 1);
  EXPECT_EQ(s.labelling.labelled, 1);
  EXPECT_TRUE(s.Changed());
  const MarkerTrajectories out = ReadC3dTrajectories(dir / "results" / "markers.c3d");
  for (const char* name : {"RFRM", "RWRA", "RWRB"}) ExpectReturned(out, walk.measured, name);
  int model_labelled = 0, swap_repaired = 0;
  for (const LabelRecord& r : ReadLabelsCsv(dir / "results" / "labels.csv")) {
    if (!r.HasFlag(kModelLabelledFlag)) continue;
    ++model_labelled;
    swap_repaired += r.HasFlag(kSwapRepairedFlag) ? 1 : 0;
    EXPECT_EQ(r.first_frame, kBackAt) << r.marker;
    EXPECT_EQ(r.last_frame, kFrames - 1) << r.marker;
  }
  EXPECT_EQ(model_labelled, 3);
  EXPECT_EQ(swap_repaired, 2);
  const MarkerTrajectories left = ReadC3dTrajectories(dir / "results" / "unlabelled.c3d");
  ASSERT_EQ(left.num_markers(), 1);
  EXPECT_EQ(left.labels[0], "U002");
}

// The left foot hidden for a second and back with none of its markers labelled, as three
// unlabelled tracks (reverse order): the IK held the foot where it was relative to the shank, so
// its markers' predictions are beyond the gate (nothing labelled without the group assignment);
// assigned as a group about the ankle the shank puts, each track takes its own label.
TEST(SessionRelabel, ReturningFootTakesItsLabelsAsAGroup) {
  const testing::SyntheticWalk walk = testing::MakeSyntheticWalk(kFrames, 120.0, 0.0005, 14);
  const std::vector<std::string> foot = {"LHEE", "LTOE", "LMT5"};
  std::vector<int> hidden;
  for (const std::string& name : foot) hidden.push_back(LabelIndex(walk.measured, name));
  const Take take = HideAndReturn(walk.measured, hidden);
  const fs::path without = testing::TempDir(), with = testing::TempDir();
  for (const fs::path& dir : {without, with}) {
    WriteTake(dir, Session(), take);
    WriteSkeletonToml(dir / "skeleton.toml", walk.humanoid.skeleton);
  }
  SessionRelabelOptions options;
  options.group_segments = false;
  const SessionRelabelSummary alone = RelabelSessionFromModel(without, {}, options);
  EXPECT_EQ(alone.labelling.labelled, 0);
  EXPECT_EQ(alone.labelling.outside_gate, 3);
  EXPECT_FALSE(alone.Changed());

  const SessionRelabelSummary s = RelabelSessionFromModel(with, {});
  EXPECT_EQ(s.segments.assigned, 1);
  EXPECT_EQ(s.segments.tracks_labelled, 3);
  EXPECT_EQ(s.segments.samples, 3L * (kFrames - kBackAt));
  EXPECT_TRUE(s.Changed());
  const MarkerTrajectories out = ReadC3dTrajectories(with / "results" / "markers.c3d");
  for (const std::string& name : foot) ExpectReturned(out, walk.measured, name);
  EXPECT_FALSE(fs::exists(with / "results" / "unlabelled.c3d"));
  int model_labelled = 0;
  for (const LabelRecord& r : ReadLabelsCsv(with / "results" / "labels.csv"))
    if (r.HasFlag(kModelLabelledFlag)) {
      ++model_labelled;
      EXPECT_EQ(r.first_frame, kBackAt) << r.marker;
      EXPECT_GE(r.confidence, 0.5) << r.marker;
    }
  EXPECT_EQ(model_labelled, 3);
}

TEST(SessionRelabel, EachSubjectLabelsItsOwnPoints) {
  const testing::SyntheticWalk walk = testing::MakeSyntheticWalk(kFrames, 120.0, 0.0005, 12);
  // Subject 2 walks the same way 1.5 m to the side.
  MarkerTrajectories both;
  both.rate_hz = 120.0;
  for (const char* prefix : {"S1:", "S2:"})
    for (const std::string& label : walk.measured.labels) both.labels.push_back(prefix + label);
  both.Resize(kFrames);
  const int n = walk.measured.num_markers();
  for (int f = 0; f < kFrames; ++f)
    for (int m = 0; m < n; ++m) {
      both.Set(f, m, walk.measured.At(f, m), 0.0005f, 3);
      both.Set(f, n + m, walk.measured.At(f, m) + Eigen::Vector3d(1.5, 0, 0), 0.0005f, 3);
    }
  const int s1_heel = LabelIndex(both, "S1:LHEE"), s2_heel = LabelIndex(both, "S2:LHEE");
  const int s2_toe = LabelIndex(both, "S2:LTOE");
  const Take take = HideAndReturn(both, {s1_heel, s2_heel, s2_toe});
  SessionConfig session = Session();
  for (const char* name : {"S1", "S2"})
    session.subjects.push_back({"humanoid",
                                "static_" + std::string(name),
                                {},
                                name,
                                name,
                                "skeleton_" + std::string(name) + ".toml",
                                ""});
  const fs::path dir = testing::TempDir();
  WriteTake(dir, session, take);
  WriteSkeletonToml(dir / "skeleton_S1.toml", walk.humanoid.skeleton);
  WriteSkeletonToml(dir / "skeleton_S2.toml", walk.humanoid.skeleton);

  const SessionRelabelSummary s = RelabelSessionFromModel(dir, {});
  EXPECT_EQ(s.subjects, 2);
  EXPECT_EQ(s.labelling.labelled, 3);
  const MarkerTrajectories out = ReadC3dTrajectories(dir / "results" / "markers.c3d");
  for (const char* label : {"S1:LHEE", "S2:LHEE", "S2:LTOE"}) ExpectReturned(out, both, label);
}

TEST(SessionRelabel, NeedsASkeletonAndMarkers) {
  const fs::path dir = testing::TempDir();
  fs::create_directories(dir / "results");
  WriteSessionToml(dir / "session.toml", Session());
  EXPECT_NE(testing::InputErrorOf([&] { RelabelSessionFromModel(dir, {}); }).find("markers.c3d"),
            std::string::npos);
  const testing::SyntheticWalk walk = testing::MakeSyntheticWalk(kFrames, 120.0, 0.0005, 13);
  WriteC3dTrajectories(dir / "results" / "markers.c3d", walk.measured);
  EXPECT_NE(testing::InputErrorOf([&] { RelabelSessionFromModel(dir, {}); }).find("skeleton.toml"),
            std::string::npos);
}

}  // namespace
}  // namespace hamilton
