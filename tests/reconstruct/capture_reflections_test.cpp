// Static reflections of a capture take are masked; a marker standing still is not.
#include "reconstruct/capture_reflections.h"

#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

struct Take {
  Rig rig = testing::RingRig(6);
  std::vector<CameraCentroids> centroids;
  std::vector<Eigen::Vector2d> reflections;  // one per camera
  long reflection_centroids = 0;
};

// 100 frames: a marker moving through the volume, one standing still, and one reflection per
// camera (a fixed pixel, in 90 % of the frames).
Take MakeTake() {
  Take take;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  take.centroids.resize(take.rig.cameras.size());
  take.reflections = {{130.0, 870.0}, {1100.0, 140.0}, {300.0, 200.0},
                      {900.0, 800.0}, {1200.0, 950.0}, {80.0, 500.0}};
  const Eigen::Vector3d still(0.3, -0.2, 0.9);
  for (int f = 0; f < 100; ++f) {
    const Eigen::Vector3d moving(-0.8 + 0.016 * f, 0.1, 1.0 + 0.003 * f);
    const std::vector<std::vector<Centroid>> views =
        testing::ProjectPoints(take.rig, {moving, still}, 0.1, 0.0, &rng, nullptr);
    for (size_t c = 0; c < views.size(); ++c) {
      std::vector<Centroid> frame = views[c];
      if (uniform(rng) < 0.9) {
        frame.push_back({take.reflections[c], 2.5});
        ++take.reflection_centroids;
      }
      take.centroids[c].frames.push_back(frame);
    }
  }
  return take;
}

TEST(CaptureReflections, ReflectionsAreMaskedAndAStillMarkerIsKept) {
  const Take take = MakeTake();
  CaptureReflectionSummary summary;
  const std::vector<ReflectionMask> masks =
      FindCaptureReflections(take.rig, take.centroids, {}, &summary);
  ASSERT_EQ(masks.size(), take.rig.cameras.size());
  for (size_t c = 0; c < masks.size(); ++c) {
    ASSERT_EQ(masks[c].centers.size(), 1u) << "camera " << c;
    EXPECT_LT((masks[c].centers[0] - take.reflections[c]).norm(), 0.5);
  }
  EXPECT_EQ(summary.reflections, static_cast<int>(take.rig.cameras.size()));
  EXPECT_EQ(summary.still_markers, static_cast<int>(take.rig.cameras.size()));
  const std::vector<CameraCentroids> kept = ApplyReflectionMasks(take.centroids, masks, &summary);
  EXPECT_EQ(summary.masked_centroids, take.reflection_centroids);
  for (const CameraCentroids& camera : kept)
    for (const std::vector<Centroid>& frame : camera.frames) EXPECT_EQ(frame.size(), 2u);
}

// MaskedCentroids copies only when a mask holds a spot: else the centroids themselves, with the
// counts ApplyReflectionMasks gives.
TEST(CaptureReflections, MaskedCentroidsCopiesOnlyWhatIsMasked) {
  const Take take = MakeTake();
  const std::vector<ReflectionMask> masks = FindCaptureReflections(take.rig, take.centroids, {});
  std::vector<CameraCentroids> storage;
  CaptureReflectionSummary summary;
  const std::vector<CameraCentroids>& kept =
      MaskedCentroids(take.centroids, masks, &storage, &summary);
  EXPECT_EQ(&kept, &storage);
  EXPECT_EQ(summary.masked_centroids, take.reflection_centroids);
  const std::vector<ReflectionMask> none(take.rig.cameras.size());
  CaptureReflectionSummary nothing;
  const std::vector<CameraCentroids>& same =
      MaskedCentroids(take.centroids, none, &storage, &nothing);
  EXPECT_EQ(&same, &take.centroids);
  EXPECT_EQ(nothing.masked_centroids, 0);
  EXPECT_EQ(nothing.camera_masked_centroids, std::vector<long>(take.rig.cameras.size(), 0));
  CaptureReflectionSummary applied;
  ApplyReflectionMasks(take.centroids, none, &applied);
  EXPECT_EQ(applied.camera_masked_centroids, nothing.camera_masked_centroids);
}

TEST(CaptureReflections, DisabledMasksNothingAndOptionsAreChecked) {
  const Take take = MakeTake();
  CaptureReflectionOptions options;
  options.enabled = false;
  for (const ReflectionMask& mask : FindCaptureReflections(take.rig, take.centroids, options))
    EXPECT_TRUE(mask.centers.empty());
  options.marker_max_rms_px = 0.0;
  EXPECT_NE(options.Check(), "");
  EXPECT_THROW(FindCaptureReflections(take.rig, take.centroids, options), std::invalid_argument);
  options = {};
  options.mask.min_share = 0.0;
  EXPECT_NE(options.Check(), "");
}

}  // namespace
}  // namespace hamilton
