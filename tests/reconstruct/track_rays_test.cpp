// Rays to start and to continue a track (Motive's rule), on hand-made tracks.
#include "reconstruct/track_rays.h"

#include <stdexcept>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

// One point per frame, seen by rays[f] cameras; one track over all frames (-1 in `gaps`).
struct Scene {
  std::vector<std::vector<FramePoint>> frames;
  Track track;
};

Scene OneTrack(const std::vector<int>& rays) {
  Scene scene;
  scene.track.first_frame = 0;
  for (size_t f = 0; f < rays.size(); ++f) {
    FramePoint p;
    for (int c = 0; c < rays[f]; ++c) p.views.emplace_back(c, 0);
    scene.frames.push_back(rays[f] > 0 ? std::vector<FramePoint>{p} : std::vector<FramePoint>{});
    scene.track.points.push_back(rays[f] > 0 ? 0 : -1);
  }
  return scene;
}

TEST(TrackRays, OfflineATrackThatStartsKeepsItsEarlierFrames) {
  const Scene scene = OneTrack({2, 2, 3, 2, 2, 4});
  TrackRaySummary summary;
  const std::vector<Track> out = ApplyTrackRayRules({scene.track}, scene.frames, {}, &summary);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].first_frame, 0);
  EXPECT_EQ(out[0].NumObserved(), 6);
  EXPECT_EQ(summary.points_dropped, 0);
}

TEST(TrackRays, InRealTimeATrackStartsAtTheFirstPointWithEnoughRays) {
  const Scene scene = OneTrack({2, 2, 3, 2, 2, 4});
  TrackRayOptions options;
  options.keep_history_before_start = false;
  TrackRaySummary summary;
  const std::vector<Track> out = ApplyTrackRayRules({scene.track}, scene.frames, options, &summary);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].first_frame, 2);
  EXPECT_EQ(out[0].last_frame(), 5);
  EXPECT_EQ(out[0].NumObserved(), 4);  // two rays continue it
  EXPECT_EQ(summary.points_dropped, 2);
  EXPECT_EQ(summary.tracks_dropped, 0);
}

TEST(TrackRays, ATwoRayGhostNeverStartsATrack) {
  const Scene scene = OneTrack({2, 2, 2, 2});
  TrackRaySummary summary;
  EXPECT_TRUE(ApplyTrackRayRules({scene.track}, scene.frames, {}, &summary).empty());
  EXPECT_EQ(summary.tracks_dropped, 1);
  EXPECT_EQ(summary.points_dropped, 4);
}

TEST(TrackRays, TheContinueRuleEndsATrackThatMayStartAgain) {
  // Start 4, continue 3: the 2-ray point ends the track, the next 4-ray point starts another;
  // the coasting frame before the end is trimmed.
  const Scene scene = OneTrack({4, 3, 0, 2, 3, 4, 3});
  TrackRayOptions options;
  options.min_rays_to_start = 4;
  options.min_rays_to_continue = 3;
  options.keep_history_before_start = false;
  TrackRaySummary summary;
  const std::vector<Track> out = ApplyTrackRayRules({scene.track}, scene.frames, options, &summary);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].first_frame, 0);
  EXPECT_EQ(out[0].last_frame(), 1);
  EXPECT_EQ(out[1].first_frame, 5);
  EXPECT_EQ(out[1].last_frame(), 6);
  EXPECT_EQ(summary.tracks_split, 1);
  EXPECT_EQ(summary.points_dropped, 2);  // frames 3 and 4
  // Offline, the second track keeps frame 4 (three rays) before its start.
  options.keep_history_before_start = true;
  const std::vector<Track> offline = ApplyTrackRayRules({scene.track}, scene.frames, options);
  ASSERT_EQ(offline.size(), 2u);
  EXPECT_EQ(offline[1].first_frame, 4);
}

TEST(TrackRays, OptionsAreChecked) {
  TrackRayOptions options;
  EXPECT_EQ(options.Check(), "");
  options.min_rays_to_continue = 1;
  EXPECT_NE(options.Check(), "");
  options.min_rays_to_continue = 3;
  options.min_rays_to_start = 2;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(ApplyTrackRayRules({}, {}, options), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
