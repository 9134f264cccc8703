// ReconstructWindowed: a short take cut into small windows gives the labels and points of the
// whole-take run, and its summary the whole-take run's counts (each frame and track once), also
// for a marker hidden from every camera across a window boundary.

#include <algorithm>
#include <set>
#include <tuple>

#include "reconstruct/windowed_reconstruct.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

struct Take {
  Rig rig;
  Skeleton skeleton;
  std::vector<CameraCentroids> centroids;
  double rate_hz = 0.0;
};

// `tiny` (6 cameras, 120 Hz, 1 s): the true rig and skeleton (this tests the windowing, not the
// calibrations), with `hidden` unseen by every camera in frames [hide_first, hide_end).
Take TinyTake(int hidden = -1, int hide_first = 0, int hide_end = 0) {
  SyntheticSessionOptions options = SyntheticPreset("tiny");
  options.seed = 5;
  const SyntheticSession session = GenerateSyntheticSession(options);
  Take take{session.rig, session.humanoid.skeleton, session.capture.centroids, options.rate_hz};
  for (size_t c = 0; c < take.centroids.size(); ++c)
    for (int f = hide_first; f < hide_end; ++f) {
      std::vector<Centroid> kept;
      const std::vector<Centroid>& frame = take.centroids[c].frames[f];
      for (size_t i = 0; i < frame.size(); ++i)
        if (session.capture.source[c][f][i] != hidden) kept.push_back(frame[i]);
      take.centroids[c].frames[f] = kept;
    }
  return take;
}

// The windowed run, its chunks joined.
MarkerTrajectories Windowed(const Take& take, const WindowOptions& window,
                            ReconstructSummary* summary, std::vector<int>* chunk_firsts,
                            const ReconstructOptions& options = {}) {
  const int frames = static_cast<int>(take.centroids[0].frames.size());
  MarkerTrajectories joined;
  const OpenCentroids open = [&]() -> CentroidRange {
    return [&](int first, int count, int /*next_first*/) {
      std::vector<CameraCentroids> out(take.centroids.size());
      for (size_t c = 0; c < out.size(); ++c)
        out[c].frames.assign(take.centroids[c].frames.begin() + first,
                             take.centroids[c].frames.begin() + first + count);
      return out;
    };
  };
  const TrajectoryChunkSink sink = [&](const MarkerTrajectories& chunk) {
    chunk_firsts->push_back(chunk.first_frame);
    if (joined.labels.empty()) {
      joined = chunk;
      return;
    }
    joined.num_frames += chunk.num_frames;
    joined.positions.insert(joined.positions.end(), chunk.positions.begin(), chunk.positions.end());
    joined.residuals.insert(joined.residuals.end(), chunk.residuals.begin(), chunk.residuals.end());
    joined.camera_masks.insert(joined.camera_masks.end(), chunk.camera_masks.begin(),
                               chunk.camera_masks.end());
  };
  *summary = ReconstructWindowed(take.rig, frames, take.rate_hz, take.skeleton, open, sink, options,
                                 window);
  return joined;
}

// Every sample: present in both or neither, the same position. Floating tolerance: the same
// points through the same arithmetic, so a nanometre.
void ExpectSameTrajectories(const MarkerTrajectories& whole, const MarkerTrajectories& windowed) {
  ASSERT_EQ(windowed.labels, whole.labels);
  ASSERT_EQ(windowed.num_frames, whole.num_frames);
  int compared = 0;
  for (int f = 0; f < whole.num_frames; ++f)
    for (int m = 0; m < whole.num_markers(); ++m) {
      ASSERT_EQ(windowed.Valid(f, m), whole.Valid(f, m))
          << "frame " << f << " marker " << whole.labels[m];
      if (!whole.Valid(f, m)) continue;
      ASSERT_LT((windowed.At(f, m) - whole.At(f, m)).norm(), 1e-9)
          << "frame " << f << " marker " << whole.labels[m];
      ++compared;
    }
  EXPECT_GT(compared, whole.num_frames * whole.num_markers() * 9 / 10);
}

// Label stretches as (marker, first, last): the stitch joins what a boundary cut.
std::set<std::tuple<std::string, int, int>> Stretches(const std::vector<LabelRecord>& labels) {
  std::set<std::tuple<std::string, int, int>> out;
  for (const LabelRecord& r : labels) out.insert({r.marker, r.first_frame, r.last_frame});
  return out;
}

WindowOptions SmallWindows() {
  WindowOptions window;
  window.window_s = 0.4;    // 48 frames: cores [0, 48), [48, 96), [96, 120)
  window.overlap_s = 0.25;  // 30 frames read on each side
  return window;
}

TEST(WindowedReconstruct, SmallWindowsGiveTheWholeTakesLabelsAndPoints) {
  const Take take = TinyTake();
  ReconstructSummary whole_summary, summary;
  const MarkerTrajectories whole =
      Reconstruct(take.rig, take.centroids, take.rate_hz, &take.skeleton, {}, &whole_summary);
  std::vector<int> firsts;
  const MarkerTrajectories windowed = Windowed(take, SmallWindows(), &summary, &firsts);
  EXPECT_EQ(firsts, (std::vector<int>{0, 48, 96}));
  ExpectSameTrajectories(whole, windowed);
  EXPECT_EQ(Stretches(summary.labels), Stretches(whole_summary.labels));
  EXPECT_EQ(summary.frames, whole_summary.frames);
  EXPECT_EQ(summary.centroids, whole_summary.centroids);
  EXPECT_NEAR(summary.coverage, whole_summary.coverage, 1e-12);
  // The take's static spots (here markers standing still in the T-pose), found in a first pass.
  EXPECT_EQ(summary.reflections.reflections, whole_summary.reflections.reflections);
  EXPECT_EQ(summary.reflections.masked_centroids, whole_summary.reflections.masked_centroids);
  // Each frame and each track counted once: the whole take's counts (the means summed in another
  // order, so to rounding).
  EXPECT_EQ(summary.tracks, whole_summary.tracks);
  EXPECT_EQ(summary.labelled_tracks, whole_summary.labelled_tracks);
  EXPECT_NEAR(summary.points_per_frame, whole_summary.points_per_frame, 1e-12);
  EXPECT_NEAR(summary.mean_views_per_point, whole_summary.mean_views_per_point, 1e-12);
  EXPECT_NEAR(summary.mean_residual_px, whole_summary.mean_residual_px, 1e-12);
  EXPECT_NEAR(summary.labelled_share, whole_summary.labelled_share, 1e-12);
  EXPECT_EQ(summary.ghost_points, whole_summary.ghost_points);
  // The events of the track-ray rules, the swaps and the gaps left, each by its frame.
  EXPECT_EQ(summary.track_rays.points_dropped, whole_summary.track_rays.points_dropped);
  EXPECT_EQ(summary.track_rays.tracks_dropped, whole_summary.track_rays.tracks_dropped);
  EXPECT_EQ(summary.track_rays.tracks_split, whole_summary.track_rays.tracks_split);
  EXPECT_EQ(summary.swaps_repaired, whole_summary.swaps_repaired);
  EXPECT_EQ(summary.gap_fill.gaps_left, whole_summary.gap_fill.gaps_left);
}

TEST(WindowedReconstruct, MarkerHiddenAcrossABoundaryKeepsItsLabel) {
  // Marker 10 unseen by every camera in frames 40..55, across the boundary at 48.
  const Take take = TinyTake(10, 40, 56);
  ReconstructSummary whole_summary, summary;
  const MarkerTrajectories whole =
      Reconstruct(take.rig, take.centroids, take.rate_hz, &take.skeleton, {}, &whole_summary);
  for (int f = 40; f < 56; ++f) ASSERT_FALSE(whole.Valid(f, 10)) << f;
  ASSERT_TRUE(whole.Valid(39, 10) && whole.Valid(56, 10));  // seen on both sides
  std::vector<int> firsts;
  const MarkerTrajectories windowed = Windowed(take, SmallWindows(), &summary, &firsts);
  ExpectSameTrajectories(whole, windowed);
  EXPECT_EQ(Stretches(summary.labels), Stretches(whole_summary.labels));
}

TEST(WindowedReconstruct, EventsInAnOverlapAreCountedOnce) {
  // Marker 10 unseen in frames 40..55, across the boundary at 48, and longer than the one fill
  // step asked for; points seen by two cameras end their tracks (a stricter continue rule),
  // so both counts have events in the overlaps that two windows see.
  const Take take = TinyTake(10, 40, 56);
  ReconstructOptions options;
  options.gap_fill.steps = {{FillMethod::kSpline, 4}};
  options.track_rays.min_rays_to_continue = 3;
  ReconstructSummary whole_summary, summary;
  const MarkerTrajectories whole =
      Reconstruct(take.rig, take.centroids, take.rate_hz, &take.skeleton, options, &whole_summary);
  std::vector<int> firsts;
  const MarkerTrajectories windowed = Windowed(take, SmallWindows(), &summary, &firsts, options);
  ExpectSameTrajectories(whole, windowed);
  ASSERT_GE(whole_summary.gap_fill.gaps_left, 1);
  ASSERT_GT(whole_summary.track_rays.points_dropped, 0);
  EXPECT_EQ(summary.gap_fill.gaps_left, whole_summary.gap_fill.gaps_left);
  EXPECT_EQ(summary.track_rays.points_dropped, whole_summary.track_rays.points_dropped);
  EXPECT_EQ(summary.track_rays.tracks_dropped, whole_summary.track_rays.tracks_dropped);
  EXPECT_EQ(summary.track_rays.tracks_split, whole_summary.track_rays.tracks_split);
  EXPECT_EQ(summary.gap_fill.gaps_filled, whole_summary.gap_fill.gaps_filled);
}

TEST(WindowedReconstruct, AWindowLongerThanTheTakeIsTheWholeTakeRun) {
  const Take take = TinyTake();
  ReconstructSummary whole_summary, summary;
  const MarkerTrajectories whole =
      Reconstruct(take.rig, take.centroids, take.rate_hz, &take.skeleton, {}, &whole_summary);
  std::vector<int> firsts;
  const MarkerTrajectories windowed = Windowed(take, WindowOptions{}, &summary, &firsts);
  EXPECT_EQ(firsts, std::vector<int>{0});
  EXPECT_EQ(windowed.positions.size(), whole.positions.size());
  for (size_t i = 0; i < whole.positions.size(); ++i) {
    ASSERT_EQ(windowed.residuals[i], whole.residuals[i]) << i;
    if (whole.residuals[i] >= 0.0f) {
      ASSERT_EQ(windowed.positions[i], whole.positions[i]) << i;
    }
  }
  EXPECT_EQ(summary.labels.size(), whole_summary.labels.size());
}

TEST(WindowedReconstruct, NeedsAMarkerSet) {
  const Take take = TinyTake();
  Skeleton no_markers = take.skeleton;
  no_markers.markers.clear();
  EXPECT_THROW(ReconstructWindowed(take.rig, 120, take.rate_hz, no_markers, {}, {}),
               std::invalid_argument);
  WindowOptions bad;
  bad.overlap_s = -1.0;
  EXPECT_FALSE(bad.Check().empty());
}

}  // namespace
}  // namespace hamilton
