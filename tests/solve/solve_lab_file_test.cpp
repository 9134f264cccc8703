// SolveLabFile streams the trial (docs/streaming.md): angles.csv and solved.c3d are byte for byte
// the files of the trial solved whole (SolveCgm1Direct or SolveCgm1Ik, SolvedC3d, WriteAnglesCsv,
// WriteC3d, as the lab-file solve wrote them before it streamed), for chunks of one frame to more
// than the trial, direct and IK, from Vicon's Plug-in Gait walk (C3D) and from a TRC of it with a
// lead-in without markers (IK holds those frames until the first solvable one) and two labels
// exchanged for a stretch (the mislabel warnings are the whole trial's too).

#include "solve/solve_lab_file.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "core/io/angles_csv.h"
#include "core/io/atomic_file.h"
#include "core/io/c3d.h"
#include "core/io/markers_io.h"
#include "core/io/trc.h"
#include "solve/calibrate_subject.h"
#include "solve/cgm1_ik.h"
#include "solve/cgm1_skeleton_toml.h"
#include "solve/marker_frame.h"
#include "solve/model_alternatives.h"
#include "solve/model_reader.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

// What the trial solved whole writes and reports.
struct Whole {
  std::string angles, solved, warnings;
  Cgm1DirectSummary direct;
  SolveSummary ik;
};

Whole SolveWhole(const fs::path& motion, const fs::path& skeleton, const std::string& method,
                 const fs::path& dir) {
  const Cgm1SkeletonFile subject = ReadCgm1SkeletonToml(skeleton);
  const MarkerTrajectories markers = ReadMarkersOnly(motion);
  const Model model = ModelForTrial(LoadModel(subject.model), MarkerIndex(markers));
  Whole whole;
  Cgm1Kinematics k;
  if (method == "ik") {
    const Cgm1IkResult ik = SolveCgm1Ik(model, subject.subject, subject.rigid, markers);
    k = ik.kinematics;
    whole.ik = ik.ik;
  } else {
    k = SolveCgm1Direct(model, subject.subject, markers);
  }
  whole.direct = k.summary;
  whole.warnings = FormatSuspectLabels(FindMislabelledMarkers(subject.rigid.skeleton, markers),
                                       markers.first_frame, motion.string());
  fs::create_directories(dir);
  WriteAnglesCsv(dir / "angles.csv", AngleTable{markers.rate_hz, k.angle_names, k.angles});
  WriteC3d(dir / "solved.c3d", SolvedC3d(model, markers, k));
  whole.angles = ReadFileToString(dir / "angles.csv");
  whole.solved = ReadFileToString(dir / "solved.c3d");
  return whole;
}

class SolveLabFileTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const fs::path static_trial = testing::SharedData(testing::kPigStatic);
    if (static_trial.empty() || !fs::exists(static_trial)) return;
    dir_ = new fs::path(testing::TempDir());
    std::ofstream(*dir_ / "subject.toml") << "[subject]\nMarkerDiameter = 16\nFlatFoot = true\n";
    CalibrateSubjectOptions options;
    options.model = "cgm1";
    CalibrateSubject(static_trial, *dir_ / "subject.toml", *dir_ / "skeleton.toml", options);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  // Solves `motion` streamed in chunks of each size and expects the whole trial's files.
  static void ExpectWholeTrialsFiles(const fs::path& motion, const std::string& method,
                                     const std::vector<int>& chunks) {
    const fs::path skeleton = *dir_ / "skeleton.toml";
    const Whole whole = SolveWhole(motion, skeleton, method, *dir_ / ("whole_" + method));
    for (int chunk : chunks) {
      SCOPED_TRACE(method + ", chunks of " + std::to_string(chunk));
      LabSolveOptions options;
      options.method = method;
      options.ik = Cgm1IkSolveOptions();
      options.chunk_frames = chunk;
      const fs::path out = *dir_ / (method + std::to_string(chunk));
      const LabSolveSummary s = SolveLabFile(motion, skeleton, out, options);
      EXPECT_TRUE(ReadFileToString(out / "angles.csv") == whole.angles);
      EXPECT_TRUE(ReadFileToString(out / "solved.c3d") == whole.solved);
      EXPECT_EQ(s.warnings, whole.warnings);
      EXPECT_EQ(s.direct.frames, whole.direct.frames);
      EXPECT_EQ(s.direct.frames_with_pelvis, whole.direct.frames_with_pelvis);
      EXPECT_EQ(s.direct.missing_markers, whole.direct.missing_markers);
      EXPECT_EQ(s.direct.ignored_labels, whole.direct.ignored_labels);
      if (method != "ik") continue;
      EXPECT_EQ(s.ik.solved_frames, whole.ik.solved_frames);
      EXPECT_EQ(s.ik.marker_rmse_mm, whole.ik.marker_rmse_mm);
      EXPECT_EQ(s.ik.max_frame_marker_rmse_mm, whole.ik.max_frame_marker_rmse_mm);
    }
  }

  static fs::path* dir_;
};

fs::path* SolveLabFileTest::dir_ = nullptr;

#define REQUIRE_SUBJECT(motion_var)                         \
  HAMILTON_REQUIRE_SHARED(motion_var, testing::kPigMotion); \
  ASSERT_NE(dir_, nullptr);                                 \
  ASSERT_TRUE(fs::exists(*dir_ / "skeleton.toml"))

TEST_F(SolveLabFileTest, DirectInChunksWritesTheWholeTrialsFiles) {
  REQUIRE_SUBJECT(motion);
  ExpectWholeTrialsFiles(motion, "direct", {1, 7, 100, 315, 5000});
}

TEST_F(SolveLabFileTest, IkInChunksWritesTheWholeTrialsFiles) {
  REQUIRE_SUBJECT(motion);
  ExpectWholeTrialsFiles(motion, "ik", {7, 2400});
}

// A TRC of the walk (no residuals, TrcStreamReader), its first 12 frames without markers and
// LKNE and LANK exchanged in frames 150-169.
TEST_F(SolveLabFileTest, TrcWithALeadInAndAMislabelWritesTheWholeTrialsFiles) {
  REQUIRE_SUBJECT(motion);
  MarkerTrajectories t = ReadMarkersOnly(motion);
  const MarkerIndex index(t);
  const int knee = index.Find("LKNE"), ankle = index.Find("LANK");
  ASSERT_GE(knee, 0);
  ASSERT_GE(ankle, 0);
  for (int f = 0; f < 12; ++f)
    for (int m = 0; m < t.num_markers(); ++m) {
      t.positions[t.Index(f, m)].setConstant(std::numeric_limits<double>::quiet_NaN());
      t.residuals[t.Index(f, m)] = -1.0f;
    }
  for (int f = 150; f < 170; ++f)
    std::swap(t.positions[t.Index(f, knee)], t.positions[t.Index(f, ankle)]);
  const fs::path trc = *dir_ / "walk.trc";
  WriteTrc(trc, t);
  const Whole whole = SolveWhole(trc, *dir_ / "skeleton.toml", "direct", *dir_ / "trc_whole");
  EXPECT_NE(whole.warnings.find("mislabelled"), std::string::npos) << whole.warnings;
  ExpectWholeTrialsFiles(trc, "direct", {7, 400});
  ExpectWholeTrialsFiles(trc, "ik", {5});
}

TEST_F(SolveLabFileTest, RefusesNoChunkAndLeavesNoFileForABadTrial) {
  REQUIRE_SUBJECT(motion);
  LabSolveOptions options;
  options.chunk_frames = 0;
  EXPECT_NE(options.Check().find("chunk_frames"), std::string::npos);
  // Labels matching nothing of the model: refused before anything is written.
  MarkerTrajectories renamed = ReadMarkersOnly(motion);
  for (std::string& label : renamed.labels) label = "X" + label;
  WriteC3dTrajectories(*dir_ / "renamed.c3d", renamed);
  const std::string error = testing::InputErrorOf(
      [&] { SolveLabFile(*dir_ / "renamed.c3d", *dir_ / "skeleton.toml", *dir_ / "bad"); });
  EXPECT_NE(error.find("no trajectory label matches"), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(*dir_ / "bad" / "angles.csv"));
  EXPECT_FALSE(fs::exists(*dir_ / "bad" / "solved.c3d"));
}

}  // namespace
}  // namespace hamilton
