// The wand and L-frame takes: the wand keeps its geometry, every marker centroid lies within the
// injected noise of the marker's projection, and reflections, spurious, lost and merged blobs all
// occur as the options ask.
#include <cmath>

#include <gtest/gtest.h>

#include "synthetic/marker_blobs.h"
#include "synthetic/rig_generator.h"
#include "synthetic/wand_take.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// RMS of a Gaussian sample of n values with standard deviation sigma: within about
// sigma * 3 / sqrt(2 n) of sigma (three standard errors).
double RmsTolerance(double sigma, size_t n) { return sigma * 3.0 / std::sqrt(2.0 * n); }

TEST(SyntheticWandTake, TheWandKeepsItsGeometry) {
  const Rig rig = GenerateSyntheticRig({}, 2);
  WandTakeOptions options;
  options.num_frames = 300;
  const WandTake take = GenerateWandTake(rig, options, 2);
  ASSERT_EQ(take.markers_in_world.size(), 300u);
  for (const std::vector<Eigen::Vector3d>& markers : take.markers_in_world) {
    ASSERT_EQ(markers.size(), 3u);
    EXPECT_NEAR((markers[1] - markers[0]).norm(), 0.12, 1e-12);
    EXPECT_NEAR((markers[2] - markers[0]).norm(), 0.50, 1e-12);
    EXPECT_NEAR((markers[2] - markers[1]).norm(), 0.38, 1e-12);
    EXPECT_GT(markers[0].z(), -0.25);  // the middle stays above height_min - half the wand
  }
}

TEST(SyntheticWandTake, CentroidsAgreeWithTheProjectionsWithinTheNoise) {
  const Rig rig = GenerateSyntheticRig({}, 3);
  WandTakeOptions options;
  options.num_frames = 400;
  const WandTake take = GenerateWandTake(rig, options, 3);
  double sum2 = 0.0;
  size_t n = 0;
  int reflections = 0, spurious = 0, merged = 0, markers_seen = 0, markers_in_view = 0;
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    const Camera& camera = rig.cameras[c];
    ASSERT_EQ(take.centroids[c].frames.size(), 400u);
    for (int f = 0; f < options.num_frames; ++f) {
      const auto& frame = take.centroids[c].frames[f];
      const auto& source = take.source[c][f];
      ASSERT_EQ(frame.size(), source.size());
      for (size_t i = 0; i < frame.size(); ++i) {
        if (source[i] == kReflectionBlob) ++reflections;
        if (source[i] == kSpuriousBlob) ++spurious;
        if (source[i] == kMergedBlob) ++merged;
        if (source[i] < 0) continue;
        ++markers_seen;
        const Eigen::Vector2d truth = *camera.Project(take.markers_in_world[f][source[i]]);
        sum2 += (frame[i].pixel - truth).squaredNorm();
        n += 2;
        EXPECT_GT(frame[i].radius, 0.0);
      }
      for (const Eigen::Vector3d& m : take.markers_in_world[f]) {
        Eigen::Vector2d pixel;
        markers_in_view += ProjectsSafely(camera, camera.cam_from_world * m, &pixel, 1.0) ? 1 : 0;
      }
    }
  }
  ASSERT_GT(n, 1000u);
  EXPECT_NEAR(std::sqrt(sum2 / n), options.blobs.noise_px, RmsTolerance(options.blobs.noise_px, n));
  const double frames = static_cast<double>(rig.cameras.size()) * options.num_frames;
  // 3 reflections shown in 90 % of frames (a few merge with a wand marker).
  EXPECT_NEAR(reflections / frames, 3 * 0.9, 0.05);
  // Poisson(0.3) spurious blobs per frame: three standard errors.
  EXPECT_NEAR(spurious / frames, 0.3, 3.0 * std::sqrt(0.3 / frames));
  EXPECT_GT(merged, 0);
  // 2 % lost at random, and a few more merged.
  const double seen_share = static_cast<double>(markers_seen) / markers_in_view;
  EXPECT_LT(seen_share, 0.985);
  EXPECT_GT(seen_share, 0.95);
}

TEST(SyntheticWandTake, ReflectionsStayPut) {
  const Rig rig = GenerateSyntheticRig({}, 4);
  WandTakeOptions options;
  options.num_frames = 100;
  const WandTake take = GenerateWandTake(rig, options, 4);
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    ASSERT_EQ(take.reflections[c].size(), 3u);
    for (int f = 0; f < options.num_frames; ++f)
      for (size_t i = 0; i < take.source[c][f].size(); ++i) {
        if (take.source[c][f][i] != kReflectionBlob) continue;
        double nearest = 1e9;
        for (const Centroid& r : take.reflections[c])
          nearest = std::min(nearest, (r.pixel - take.centroids[c].frames[f][i].pixel).norm());
        EXPECT_LT(nearest, 6.0 * options.blobs.noise_px);
      }
  }
}

TEST(MarkerBlobs, OverlappingBlobsMergeAtTheirAreaWeightedCentre) {
  const Rig rig = GenerateSyntheticRig({}, 5);
  const Camera& camera = rig.cameras[0];
  MarkerBlobOptions options;
  options.noise_px = 0.0;
  options.dropout = 0.0;
  options.spurious_per_frame = 0.0;
  // Two markers 2 mm apart along the image x axis, at the camera's aim: their blobs overlap.
  const Rigid3d world_from_cam = camera.cam_from_world.Inverse();
  const Eigen::Vector3d a = world_from_cam * Eigen::Vector3d(0.0, 0.0, 4.0);
  const Eigen::Vector3d b = world_from_cam * Eigen::Vector3d(0.002, 0.0, 4.0);
  Rng rng(1);
  std::vector<int> source;
  const std::vector<Centroid> blobs = ImageMarkerBlobs(camera, {a, b}, {}, options, &rng, &source);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(source[0], kMergedBlob);
  const Eigen::Vector2d expected = 0.5 * (*camera.Project(a) + *camera.Project(b));  // equal radii
  EXPECT_LT((blobs[0].pixel - expected).norm(), 0.01);
  // 20 cm apart they stay two blobs.
  const Eigen::Vector3d c = world_from_cam * Eigen::Vector3d(0.2, 0.0, 4.0);
  EXPECT_EQ(ImageMarkerBlobs(camera, {a, c}, {}, options, &rng).size(), 2u);
}

TEST(SyntheticLFrameTake, EveryCameraSeesTheStillFrame) {
  const Rig rig = GenerateSyntheticRig({}, 6);
  const std::vector<Eigen::Vector3d> layout = {
      {0.0, 0.0, 0.012}, {0.20, 0.0, 0.012}, {0.45, 0.0, 0.012}, {0.0, 0.30, 0.012}};
  MarkerBlobOptions options;
  options.spurious_per_frame = 0.0;
  const std::vector<std::vector<Centroid>> no_reflections(rig.cameras.size());
  const std::vector<CameraCentroids> take =
      GenerateLFrameTake(rig, layout, 20, no_reflections, options, 6);
  ASSERT_EQ(take.size(), rig.cameras.size());
  for (const CameraCentroids& camera : take) {
    ASSERT_EQ(camera.frames.size(), 20u);
    for (const auto& frame : camera.frames) EXPECT_EQ(frame.size(), 4u);
  }
}

TEST(SyntheticWandTake, BadOptionsAreRefused) {
  const Rig rig = GenerateSyntheticRig({}, 1);
  WandTakeOptions options;
  options.markers_m = {0.0, 0.5, 0.12};
  EXPECT_THROW(GenerateWandTake(rig, options, 1), std::invalid_argument);
  options = WandTakeOptions();
  options.blobs.dropout = 1.0;
  EXPECT_THROW(GenerateWandTake(rig, options, 1), std::invalid_argument);
}

// `hamilton synth --wand-markers N`: one marker alone and the two-marker wand are takes too.
TEST(SyntheticWandTake, OneAndTwoMarkerWands) {
  EXPECT_EQ(StandardWandMarkers(1), std::vector<double>{0.0});
  EXPECT_EQ(StandardWandMarkers(2), (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(StandardWandMarkers(3), (std::vector<double>{0.0, 0.12, 0.5}));
  EXPECT_THROW(StandardWandMarkers(4), std::invalid_argument);
  const Rig rig = GenerateSyntheticRig({}, 4);
  for (int n : {1, 2}) {
    WandTakeOptions options;
    options.markers_m = StandardWandMarkers(n);
    options.num_frames = 50;
    const WandTake take = GenerateWandTake(rig, options, 4);
    for (const std::vector<Eigen::Vector3d>& markers : take.markers_in_world) {
      ASSERT_EQ(static_cast<int>(markers.size()), n);
      if (n == 2) {
        EXPECT_NEAR((markers[1] - markers[0]).norm(), 0.5, 1e-12);
      }
    }
  }
  WandTakeOptions none;
  none.markers_m.clear();
  EXPECT_NE(none.Check(), "");
}

}  // namespace
}  // namespace hamilton
