// FindStaticReflections: a blob at the same place in most frames is masked, moving blobs are not.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/reflection_mask.h"

namespace hamilton {
namespace {

TEST(ReflectionMask, MasksTheBlobThatStaysAndKeepsTheOnesThatMove) {
  CameraCentroids take;
  const Eigen::Vector2d reflection(400.3, 300.8);  // near a cell border of the 4 px grid
  for (int f = 0; f < 200; ++f) {
    std::vector<Centroid>& frame = take.frames.emplace_back();
    // A wand marker sweeping the image, and the reflection (jittered) in 70 % of frames.
    frame.push_back({Eigen::Vector2d(5.0 * f, 2.0 * f + 10.0), 2.0});
    if (f % 10 < 7)
      frame.push_back(
          {reflection + Eigen::Vector2d(0.3 * ((f % 3) - 1), 0.3 * ((f % 5) - 2) / 2), 2.5});
  }
  const ReflectionMask mask = FindStaticReflections(take, {});
  ASSERT_EQ(mask.centers.size(), 1u);
  EXPECT_LT((mask.centers[0] - reflection).norm(), 0.2);
  EXPECT_TRUE(mask.Masks(reflection + Eigen::Vector2d(1.0, 1.0)));
  EXPECT_FALSE(mask.Masks(Eigen::Vector2d(100.0, 50.0)));
  const std::vector<Centroid> kept = mask.Apply(take.frames[0]);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].pixel, Eigen::Vector2d(0.0, 10.0));
}

TEST(ReflectionMask, ABlobInFewFramesIsNotAReflection) {
  CameraCentroids take;
  for (int f = 0; f < 100; ++f) {
    std::vector<Centroid>& frame = take.frames.emplace_back();
    if (f < 20) frame.push_back({Eigen::Vector2d(50.0, 60.0), 2.0});  // a wand held still briefly
  }
  EXPECT_TRUE(FindStaticReflections(take, {}).centers.empty());
  ReflectionMaskOptions options;
  options.min_share = 0.0;
  EXPECT_THROW(FindStaticReflections(take, options), std::invalid_argument);
}

// A take added to StaticSpotGrid in pieces gives FindStaticReflections' mask exactly; a spot
// present in 60 % of the take but in few frames of a piece is still found.
TEST(ReflectionMask, SpotGridInPiecesIsTheWholeTakesMask) {
  CameraCentroids take;
  for (int f = 0; f < 300; ++f) {
    std::vector<Centroid>& frame = take.frames.emplace_back();
    frame.push_back({Eigen::Vector2d(3.0 * f, 2.0 * f + 10.0), 2.0});
    if (f < 180) frame.push_back({Eigen::Vector2d(700.2 + 0.01 * (f % 7), 80.9), 2.5});
  }
  const ReflectionMask whole = FindStaticReflections(take, {});
  ASSERT_EQ(whole.centers.size(), 1u);
  StaticSpotGrid grid({});
  for (int first = 0; first < 300; first += 70) {
    CameraCentroids piece;
    piece.frames.assign(take.frames.begin() + first,
                        take.frames.begin() + std::min(300, first + 70));
    grid.Add(first, piece);
  }
  const ReflectionMask pieces = grid.Mask(300);
  ASSERT_EQ(pieces.centers.size(), 1u);
  EXPECT_EQ(pieces.centers[0], whole.centers[0]);
  EXPECT_EQ(pieces.radius_px, whole.radius_px);
}

// A spot spread evenly over a 3 x 3 block of cells (a ninth of its frames in each) is found when
// the block holds min_share of the frames and not one frame less; a spot at negative pixels (cells
// left of and above the image's first) too.
TEST(ReflectionMask, ASpotSpreadOverItsBlockCountsEveryCell) {
  const ReflectionMaskOptions options;  // min_share 0.3 of 300 frames: 90
  for (const int frames_with_spot : {90, 89}) {
    CameraCentroids take;
    for (int f = 0; f < 300; ++f) {
      std::vector<Centroid>& frame = take.frames.emplace_back();
      frame.push_back({Eigen::Vector2d(3.0 * f, 2.0 * f + 10.0), 2.0});
      if (f < frames_with_spot)  // cell centres of the block around cell (100, 75)
        frame.push_back(
            {Eigen::Vector2d(4.0 * (99 + f % 3) + 2.0, 4.0 * (74 + f / 3 % 3) + 2.0), 2.5});
      if (f % 2 == 0) frame.push_back({Eigen::Vector2d(-1.9, -2.3), 2.5});
    }
    const ReflectionMask mask = FindStaticReflections(take, options);
    const bool spread_found = std::any_of(mask.centers.begin(), mask.centers.end(),
                                          [](const Eigen::Vector2d& c) { return c.x() > 0.0; });
    EXPECT_EQ(spread_found, frames_with_spot == 90) << frames_with_spot << " frames";
    ASSERT_FALSE(mask.centers.empty());
    EXPECT_LT((mask.centers.front() - Eigen::Vector2d(-1.9, -2.3)).norm(), 1e-9);
  }
}

// Blobs far off the image (stray values: beyond the dense index, in its overflow) change nothing
// of the spots on it, and a static spot far off is found as well as one on the image.
TEST(ReflectionMask, StrayBlobsFarOffTheImage) {
  CameraCentroids take;
  for (int f = 0; f < 200; ++f) {
    std::vector<Centroid>& frame = take.frames.emplace_back();
    frame.push_back({Eigen::Vector2d(5.0 * f, 2.0 * f + 10.0), 2.0});
    frame.push_back({Eigen::Vector2d(400.3 + 0.01 * (f % 5), 300.8), 2.5});
  }
  const ReflectionMask clean = FindStaticReflections(take, {});
  ASSERT_EQ(clean.centers.size(), 1u);
  for (int f = 0; f < 200; ++f) {
    take.frames[f].push_back({Eigen::Vector2d(1e7 + 9.0 * f, -3e5), 2.0});  // moving, far off
    take.frames[f].push_back({Eigen::Vector2d(-2e6, 4e6 + 0.01 * (f % 3)), 2.0});  // static
  }
  const ReflectionMask stray = FindStaticReflections(take, {});
  ASSERT_EQ(stray.centers.size(), 2u);
  const bool far_first = stray.centers[0].x() < 0.0;  // the centres come in order of their cells
  EXPECT_EQ(stray.centers[far_first ? 1 : 0], clean.centers[0]);
  EXPECT_LT((stray.centers[far_first ? 0 : 1] - Eigen::Vector2d(-2e6, 4e6 + 0.01)).norm(), 0.01);
}

}  // namespace
}  // namespace hamilton
