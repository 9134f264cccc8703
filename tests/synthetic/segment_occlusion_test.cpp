// Whole-segment occlusions of the synthetic capture (synthetic/segment_occlusion.h): the parser of
// `hamilton synth --segment-occlusion`, the blackouts of a segment's markers, and a capture take
// in which no camera sees them over those frames (and cameras do before and after).
#include "synthetic/segment_occlusion.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "core/error.h"
#include "synthetic/humanoid.h"
#include "synthetic/synthetic_session.h"

namespace hamilton {
namespace {

TEST(SegmentOcclusion, ParsesSegmentTimeAndSeconds) {
  const SegmentOcclusion o = ParseSegmentOcclusion("foot_l:0.8:1");
  EXPECT_EQ(o.segment, "foot_l");
  EXPECT_DOUBLE_EQ(o.time_s, 0.8);
  EXPECT_DOUBLE_EQ(o.duration_s, 1.0);
  for (const char* bad : {"foot_l", "foot_l:0.8", "foot_l:0.8:1:2", ":0.8:1", "foot_l:x:1",
                          "foot_l:-1:1", "foot_l:0.8:0", "foot_l:0.8:11", "foot_l:0.8:1s"})
    EXPECT_THROW(ParseSegmentOcclusion(bad), InputError) << bad;
}

TEST(SegmentOcclusion, BlackoutsCoverEveryMarkerOfTheSegment) {
  const Skeleton skeleton = MakeHumanoid().skeleton;
  const int foot = *skeleton.FindSegment("foot_l");
  const long markers = std::count_if(skeleton.markers.begin(), skeleton.markers.end(),
                                     [&](const MarkerAttachment& m) { return m.segment == foot; });
  ASSERT_GE(markers, 3);
  const std::vector<LongOcclusion> b =
      SegmentBlackouts(skeleton, {{"foot_l", 0.5, 1.0}, {"foot_l", 1.5, 2.0}}, 240.0, 480);
  ASSERT_EQ(static_cast<long>(b.size()), 2 * markers);
  for (int i = 0; i < markers; ++i) {
    EXPECT_EQ(skeleton.markers[b[i].marker].segment, foot);
    EXPECT_EQ(b[i].first_frame, 120);
    EXPECT_EQ(b[i].last_frame, 359);  // [120, 360)
    EXPECT_EQ(b[i].camera, -1);
    EXPECT_EQ(b[markers + i].first_frame, 360);
    EXPECT_EQ(b[markers + i].last_frame, 479);  // clipped to the take
  }
  EXPECT_THROW(SegmentBlackouts(skeleton, {{"wing_l", 0.5, 1.0}}, 240.0, 480),
               std::invalid_argument);
  EXPECT_THROW(SegmentBlackouts(skeleton, {{"foot_l", 2.0, 1.0}}, 240.0, 480),
               std::invalid_argument);
  ASSERT_TRUE(skeleton.FindSegment("toes_l").has_value());
  EXPECT_THROW(SegmentBlackouts(skeleton, {{"toes_l", 0.5, 1.0}}, 240.0, 480),
               std::invalid_argument);  // a segment without markers
}

TEST(SegmentOcclusion, NoCameraSeesTheSegmentOverItsFrames) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.segment_occlusions = {{"forearm_r", 0.3, 0.5}};
  const SyntheticSession session = GenerateSyntheticSession(options);
  ASSERT_FALSE(session.segment_blackouts.empty());
  const int n = session.capture.num_markers;
  for (const LongOcclusion& b : session.segment_blackouts) {
    EXPECT_EQ(b.first_frame, 36);
    EXPECT_EQ(b.last_frame, 95);
    int seen_before = 0, seen_after = 0;
    for (int f = 0; f < session.capture.num_frames; ++f) {
      const int cameras = session.capture.cameras_seeing[static_cast<size_t>(f) * n + b.marker];
      if (f >= b.first_frame && f <= b.last_frame) {
        EXPECT_EQ(cameras, 0) << f;
      }
      if (f < b.first_frame) seen_before += cameras >= 2;
      if (f > b.last_frame) seen_after += cameras >= 2;
    }
    EXPECT_GT(seen_before, 0);
    EXPECT_GT(seen_after, 0);
  }
  // The static take is not occluded.
  for (int f = 0; f < session.static_take.num_frames; ++f)
    for (const LongOcclusion& b : session.segment_blackouts)
      if (session.static_take.cameras_seeing[static_cast<size_t>(f) * n + b.marker] > 0) return;
  ADD_FAILURE() << "the static take lost the occluded segment";
}

}  // namespace
}  // namespace hamilton
