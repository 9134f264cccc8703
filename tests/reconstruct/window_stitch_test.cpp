// The stitching of windowed reconstruction: windows of a take, records cut to a window's core and
// joined across boundaries, camera changes owned by the window whose core holds them.

#include "reconstruct/window_stitch.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(WindowStitch, WindowsCoverTheTakeOnceWithOverlapsClipped) {
  const std::vector<WindowSpan> spans = TakeWindows(250, 100, 20);
  ASSERT_EQ(spans.size(), 3u);
  EXPECT_EQ(spans[0].read_first, 0);
  EXPECT_EQ(spans[0].read_end, 120);
  EXPECT_EQ(spans[1].read_first, 80);
  EXPECT_EQ(spans[1].core_first, 100);
  EXPECT_EQ(spans[1].read_end, 220);
  EXPECT_EQ(spans[2].core_end, 250);
  EXPECT_EQ(spans[2].read_end, 250);
  EXPECT_EQ(spans[2].core_frames(), 50);
  EXPECT_EQ(TakeWindows(100, 100, 20).size(), 1u);
  EXPECT_TRUE(TakeWindows(0, 100, 20).empty());
}

TEST(WindowStitch, LabelStretchesCutByABoundaryBecomeOne) {
  const std::vector<WindowSpan> spans = TakeWindows(200, 100, 20);
  std::vector<LabelRecord> take;
  // Window 0 reads [0, 120): LASI over [10, 119] runs past its core; RASI ends in it.
  AppendWindowLabels({{"LASI", 10, 119, 0.9, {}}, {"RASI", 0, 50, 0.8, {}}}, spans[0], &take);
  // Window 1 reads [80, 200): LASI from its start (frame 80) on, RASI begins anew at 150.
  AppendWindowLabels({{"LASI", 0, 119, 0.7, {"swap_repaired"}}, {"RASI", 70, 119, 0.6, {}}},
                     spans[1], &take);
  ASSERT_EQ(take.size(), 3u);
  EXPECT_EQ(take[0].marker, "LASI");
  EXPECT_EQ(take[0].first_frame, 10);
  EXPECT_EQ(take[0].last_frame, 199);
  EXPECT_DOUBLE_EQ(take[0].confidence, 0.7);  // the lower
  EXPECT_TRUE(take[0].HasFlag("swap_repaired"));
  EXPECT_EQ(take[1].last_frame, 50);
  EXPECT_EQ(take[2].first_frame, 150);
  EXPECT_EQ(take[2].last_frame, 199);
}

TEST(WindowStitch, StretchesInAnOverlapOnlyBelongToTheCoreThatHoldsThem) {
  const std::vector<WindowSpan> spans = TakeWindows(200, 100, 20);
  std::vector<LabelRecord> take;
  AppendWindowLabels({{"LKNE", 105, 115, 0.9, {}}}, spans[0], &take);  // frames 105..115: overlap
  EXPECT_TRUE(take.empty());
}

TEST(WindowStitch, FillsJoinOnlyTheSameMethod) {
  const std::vector<WindowSpan> spans = TakeWindows(200, 100, 20);
  std::vector<FillRecord> take;
  AppendWindowFills({{"LASI", 95, 105, "spline"}, {"RASI", 90, 110, "spline"}}, spans[0], &take);
  AppendWindowFills({{"LASI", 15, 25, "spline"}, {"RASI", 10, 30, "pattern"}}, spans[1], &take);
  ASSERT_EQ(take.size(), 3u);
  EXPECT_EQ(take[0].first_frame, 95);
  EXPECT_EQ(take[0].last_frame, 105);
  EXPECT_EQ(take[1].last_frame, 99);
  EXPECT_EQ(take[2].method, "pattern");
  EXPECT_EQ(take[2].first_frame, 100);
}

TEST(WindowStitch, CameraChangesInTakeFramesFromTheirCore) {
  const std::vector<WindowSpan> spans = TakeWindows(200, 100, 20);
  CameraChange in_core, in_overlap;
  in_core.from_frame = 30;     // window 1: take frame 110
  in_overlap.from_frame = 10;  // take frame 90: window 0's
  const std::vector<CameraChange> kept = WindowChangesInCore({in_core, in_overlap}, spans[1]);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].from_frame, 110);
}

TEST(WindowStitch, SliceKeepsTheFramesSamples) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A", "B"};
  t.Resize(10);
  t.Set(4, 1, Eigen::Vector3d(1, 2, 3), 0.5f, 3);
  const MarkerTrajectories s = SliceFrames(t, 3, 4);
  EXPECT_EQ(s.num_frames, 4);
  EXPECT_TRUE(s.Valid(1, 1));
  EXPECT_FALSE(s.Valid(0, 1));
  EXPECT_EQ(s.At(1, 1), Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.camera_masks[s.Index(1, 1)], 3);
  EXPECT_THROW(SliceFrames(t, 8, 4), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
