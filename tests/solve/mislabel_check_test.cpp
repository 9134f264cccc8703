#include "solve/mislabel_check.h"

#include <cstdio>
#include <random>
#include <utility>

#include <gtest/gtest.h>

#include "solve/model_reader.h"
#include "tests/core/trajectories_testing.h"
#include "tests/solve/pig_testing.h"
#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

int Column(const MarkerTrajectories& t, const std::string& name) {
  for (int m = 0; m < t.num_markers(); ++m)
    if (t.labels[m] == name || t.labels[m].ends_with(":" + name)) return m;
  return -1;
}

// Exchanges the samples of two trajectories over frames [first, last].
void ExchangeLabels(MarkerTrajectories* t, const std::string& a, const std::string& b, int first,
                    int last) {
  const int ca = Column(*t, a), cb = Column(*t, b);
  ASSERT_GE(ca, 0);
  ASSERT_GE(cb, 0);
  for (int f = first; f <= last; ++f) {
    std::swap(t->positions[t->Index(f, ca)], t->positions[t->Index(f, cb)]);
    std::swap(t->residuals[t->Index(f, ca)], t->residuals[t->Index(f, cb)]);
  }
}

// 2 mm of noise per axis: the worst pair distance error over 240 frames stays far below the 40 mm
// gate, so a clean take must give no warning.
TEST(MislabelCheck, CleanTakeHasNoSuspect) {
  std::mt19937 rng(3);
  const Skeleton skeleton = testing::TestSkeleton();
  const MarkerTrajectories t =
      testing::Trajectories(skeleton, testing::SmoothMotion(skeleton, 240, rng), rng, 0.002);
  EXPECT_TRUE(FindMislabelledMarkers(skeleton, t).empty());
}

TEST(MislabelCheck, LabelsExchangedBetweenSegmentsAreFoundOverTheirFrames) {
  std::mt19937 rng(4);
  const Skeleton skeleton = testing::TestSkeleton();
  MarkerTrajectories t =
      testing::Trajectories(skeleton, testing::SmoothMotion(skeleton, 240, rng), rng, 0.002);
  ExchangeLabels(&t, "thigh_l_m1", "thigh_r_m1", 50, 69);
  const std::vector<SuspectLabel> s = FindMislabelledMarkers(skeleton, t);
  ASSERT_EQ(s.size(), 2u);
  for (const SuspectLabel& x : s) {
    EXPECT_TRUE(x.marker == "thigh_l_m1" || x.marker == "thigh_r_m1") << x.marker;
    EXPECT_EQ(x.first_frame, 50);
    EXPECT_EQ(x.last_frame, 69);
    EXPECT_GT(x.max_error_m, 0.04);
  }
  const std::string text = FormatSuspectLabels(s, 1, "walk.c3d");
  EXPECT_NE(text.find("walk.c3d: thigh_l_m1 looks mislabelled in frames 51-70"), std::string::npos)
      << text;
}

// A segment with only two markers in view: the one whose sample jumped takes the blame.
TEST(MislabelCheck, OnTwoMarkerSegmentTheMarkerThatJumpedIsBlamed) {
  std::mt19937 rng(5);
  Skeleton skeleton = testing::TestSkeleton();
  std::erase_if(skeleton.markers, [](const MarkerAttachment& m) { return m.name == "shank_l_m3"; });
  MarkerTrajectories t =
      testing::Trajectories(skeleton, testing::SmoothMotion(skeleton, 240, rng), rng, 0.002);
  const int shank = Column(t, "shank_l_m1"), foot = Column(t, "foot_l_m1");
  for (int f = 30; f <= 39; ++f) t.positions[t.Index(f, shank)] = t.At(f, foot);
  const std::vector<SuspectLabel> s = FindMislabelledMarkers(skeleton, t);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].marker, "shank_l_m1");
  EXPECT_EQ(s[0].first_frame, 30);
  EXPECT_EQ(s[0].last_frame, 39);
}

// MislabelFinder fed chunks of `chunk` frames: FindMislabelledMarkers's suspects.
void ExpectChunkedFindsTheSame(const Skeleton& skeleton, const MarkerTrajectories& t, int chunk) {
  MislabelFinder finder(skeleton, t.labels);
  for (int f = 0; f < t.num_frames; f += chunk)
    finder.Add(testing::Frames(t, f, std::min(chunk, t.num_frames - f)));
  const std::vector<SuspectLabel> whole = FindMislabelledMarkers(skeleton, t);
  const std::vector<SuspectLabel> chunked = finder.Result();
  ASSERT_EQ(chunked.size(), whole.size()) << "chunks of " << chunk;
  ASSERT_FALSE(whole.empty());
  for (size_t i = 0; i < whole.size(); ++i) {
    EXPECT_EQ(chunked[i].marker, whole[i].marker);
    EXPECT_EQ(chunked[i].first_frame, whole[i].first_frame);
    EXPECT_EQ(chunked[i].last_frame, whole[i].last_frame);
    EXPECT_EQ(chunked[i].max_error_m, whole[i].max_error_m);
  }
}

// Runs cut by chunk boundaries, and the two-marker blame that looks at the frame before.
TEST(MislabelCheck, InChunksFindsWhatTheWholeTakeFinds) {
  std::mt19937 rng(6);
  Skeleton skeleton = testing::TestSkeleton();
  std::erase_if(skeleton.markers, [](const MarkerAttachment& m) { return m.name == "shank_l_m3"; });
  MarkerTrajectories t =
      testing::Trajectories(skeleton, testing::SmoothMotion(skeleton, 120, rng), rng, 0.002);
  ExchangeLabels(&t, "thigh_l_m1", "thigh_r_m1", 50, 69);
  const int shank = Column(t, "shank_l_m1"), foot = Column(t, "foot_l_m1");
  for (int f = 30; f <= 39; ++f) t.positions[t.Index(f, shank)] = t.At(f, foot);
  for (int f = 110; f < 120; ++f) t.positions[t.Index(f, shank)] = t.At(f, foot);  // to the end
  for (int chunk : {1, 7, 31, 120}) ExpectChunkedFindsTheSame(skeleton, t, chunk);
}

TEST(MislabelCheck, OptionsAreChecked) {
  MislabelCheckOptions o;
  EXPECT_EQ(o.Check(), "");
  o.gate_m = 0.0;
  EXPECT_NE(o.Check(), "");
  o = {};
  o.min_frames = 0;
  EXPECT_NE(o.Check(), "");
}

// Vicon's walk against the skeleton calibrated on its static trial: soft tissue alone raises no
// warning; LKNE and RKNE exchanged for 20 frames are both found there, and only there.
TEST(MislabelCheck, PlugInGaitWalk) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const Cgm1Calibration calibration = testing::CalibratePig(LoadModel("cgm1"), static_path);
  MarkerTrajectories walk = C3dToTrajectories(ReadC3d(motion_path));
  const Skeleton& skeleton = calibration.rigid.skeleton;
  MislabelCheckOptions tight;
  tight.gate_m = 0.02;
  std::printf("pairs off by more than 20 mm on the clean walk: %zu stretches\n",
              FindMislabelledMarkers(skeleton, walk, tight).size());
  EXPECT_TRUE(FindMislabelledMarkers(skeleton, walk).empty())
      << FormatSuspectLabels(FindMislabelledMarkers(skeleton, walk), walk.first_frame, "walk");
  ExchangeLabels(&walk, "LKNE", "RKNE", 100, 119);
  const std::vector<SuspectLabel> s = FindMislabelledMarkers(skeleton, walk);
  ASSERT_EQ(s.size(), 2u) << FormatSuspectLabels(s, walk.first_frame, "walk");
  for (const SuspectLabel& x : s) {
    EXPECT_EQ(x.first_frame, 100) << x.marker;
    EXPECT_EQ(x.last_frame, 119) << x.marker;
  }
}

}  // namespace
}  // namespace hamilton
