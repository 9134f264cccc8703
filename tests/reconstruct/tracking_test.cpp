#include "reconstruct/tracking.h"

#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "tests/testing.h"

namespace hamilton {
namespace {

// Points of frames built from truth trajectories: frames[f][k] comes from marker truth[f][k].
struct Scene {
  std::vector<std::vector<FramePoint>> frames;
  std::vector<std::vector<int>> truth;
};

// Checks that no track holds points of two markers; returns the number of tracks per marker.
std::map<int, int> TracksPerMarker(const Scene& scene, const std::vector<Track>& tracks) {
  std::map<int, int> count;
  for (const Track& track : tracks) {
    int marker = -1;
    for (int f = track.first_frame; f <= track.last_frame(); ++f) {
      if (!track.Has(f)) continue;
      const int m = scene.truth[f][track.PointAt(f)];
      if (marker < 0) marker = m;
      EXPECT_EQ(m, marker) << "a track switched markers at frame " << f;
    }
    ++count[marker];
  }
  return count;
}

// Pairs of markers crossing at 2-3 m/s each with 12-20 mm between them at the closest approach,
// circles at 1.5 revolutions per second, 240 Hz, 0.4 mm noise, 3 % of samples missing.
Scene CrossingScene(double rate_hz, std::mt19937* rng) {
  std::normal_distribution<double> noise(0.0, 0.0004);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene scene;
  const int frames = static_cast<int>(rate_hz);  // one second
  for (int f = 0; f < frames; ++f) {
    const double t = f / rate_hz - 0.5;
    std::vector<Eigen::Vector3d> truth;
    for (int pair = 0; pair < 4; ++pair) {
      const double speed = 2.0 + 0.3 * pair;
      const double gap = 0.012 + 0.002 * pair;
      const Eigen::Vector3d center(0.5 * pair, 0.0, 1.0);
      truth.push_back(center + Eigen::Vector3d(speed * t, gap / 2, 0.0));
      truth.push_back(center + Eigen::Vector3d(-speed * t, -gap / 2, 0.1 * t));
    }
    for (int c = 0; c < 4; ++c) {
      const double a = 2.0 * M_PI * 1.5 * f / rate_hz + c * M_PI / 2;
      truth.push_back(Eigen::Vector3d(0.6 * std::cos(a), 0.6 * std::sin(a) - 1.0, 1.2));
    }
    scene.frames.emplace_back();
    scene.truth.emplace_back();
    for (size_t m = 0; m < truth.size(); ++m) {
      if (u(*rng) < 0.03) continue;
      FramePoint p;
      p.position = truth[m] + Eigen::Vector3d(noise(*rng), noise(*rng), noise(*rng));
      scene.frames.back().push_back(p);
      scene.truth.back().push_back(static_cast<int>(m));
    }
  }
  return scene;
}

TEST(Tracking, KeepsIdentitiesThroughCrossings) {
  for (double rate : {240.0, 120.0}) {
    std::mt19937 rng(21);
    const Scene scene = CrossingScene(rate, &rng);
    TrackingSummary summary;
    const std::vector<Track> tracks = TrackPoints(scene.frames, rate, {}, &summary);
    const std::map<int, int> per_marker = TracksPerMarker(scene, tracks);
    EXPECT_EQ(per_marker.size(), 12u);
    // Short dropouts are bridged: one track per marker.
    for (const auto& [marker, count] : per_marker) EXPECT_EQ(count, 1) << "marker " << marker;
    EXPECT_EQ(summary.tracks, 12);
  }
}

TEST(Tracking, LongGapsEndTracks) {
  std::mt19937 rng(22);
  Scene scene;
  for (int f = 0; f < 100; ++f) {
    scene.frames.emplace_back();
    scene.truth.emplace_back();
    if (f >= 40 && f < 60) continue;  // gone for 20 frames
    FramePoint p;
    p.position = Eigen::Vector3d(0.001 * f, 0.0, 1.0);
    scene.frames.back().push_back(p);
    scene.truth.back().push_back(0);
  }
  const std::vector<Track> tracks = TrackPoints(scene.frames, 240.0);
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0].first_frame, 0);
  EXPECT_EQ(tracks[0].last_frame(), 39);
  EXPECT_EQ(tracks[1].first_frame, 60);
  EXPECT_EQ(tracks[1].NumObserved(), 40);
}

TEST(Tracking, EveryPointInOneTrack) {
  std::mt19937 rng(23);
  const Scene scene = CrossingScene(240.0, &rng);
  const std::vector<Track> tracks = TrackPoints(scene.frames, 240.0);
  std::vector<std::vector<int>> uses(scene.frames.size());
  for (size_t f = 0; f < scene.frames.size(); ++f) uses[f].assign(scene.frames[f].size(), 0);
  for (const Track& t : tracks)
    for (int f = t.first_frame; f <= t.last_frame(); ++f)
      if (t.Has(f)) ++uses[f][t.PointAt(f)];
  for (const auto& frame : uses)
    for (int n : frame) EXPECT_EQ(n, 1);
}

// The search looks only within each prediction's gate: a point exactly at the gate of a newborn
// track (min_gate_m + max_speed_mps / rate) joins it, one a hair beyond starts a track of its own;
// of two points as near, the lower index is taken.
TEST(Tracking, GateBoundaryAndTiesAsTheExhaustiveSearch) {
  const TrackingOptions options;
  const double gate = options.min_gate_m + options.max_speed_mps * (1.0 / 240.0);
  for (const double x : {gate, gate * (1.0 + 1e-9)}) {
    std::vector<std::vector<FramePoint>> frames(2);
    frames[0].resize(1);
    frames[0][0].position = Eigen::Vector3d(0.3, -0.2, 1.0);
    frames[1].resize(1);
    frames[1][0].position = frames[0][0].position + Eigen::Vector3d(x, 0.0, 0.0);
    const std::vector<Track> tracks = TrackPoints(frames, 240.0, options);
    EXPECT_EQ(tracks.size(), x == gate ? 1u : 2u) << x;
  }
  std::vector<std::vector<FramePoint>> frames(2);
  frames[0].resize(1);
  frames[1].resize(3);
  frames[1][0].position = Eigen::Vector3d(0.5, 0.0, 0.0);  // far: a track of its own
  frames[1][1].position = Eigen::Vector3d(0.0, 0.01, 0.0);
  frames[1][2].position = Eigen::Vector3d(0.0, -0.01, 0.0);  // as near as point 1
  const std::vector<Track> tracks = TrackPoints(frames, 240.0, options);
  ASSERT_EQ(tracks.size(), 3u);
  EXPECT_EQ(tracks[0].PointAt(1), 1);
}

TEST(Tracking, OptionsAreChecked) {
  TrackingOptions options;
  EXPECT_EQ(options.Check(), "");
  options.min_gate_m = 0.0;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(TrackPoints({}, 240.0, options), std::invalid_argument);
  EXPECT_THROW(TrackPoints({}, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
