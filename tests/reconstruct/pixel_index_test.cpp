#include "reconstruct/pixel_index.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace hamilton {
namespace {

// The nearest within a radius as a scan in index order keeping the last best chooses, and the
// count within the radius.
int Scan(const std::vector<Eigen::Vector2d>& pixels, const Eigen::Vector2d& query, double radius,
         int* count) {
  double best = radius * radius;
  int best_index = -1;
  *count = 0;
  for (int k = 0; k < static_cast<int>(pixels.size()); ++k) {
    const double d2 = (pixels[k] - query).squaredNorm();
    if (!(d2 <= radius * radius)) continue;
    ++*count;
    if (d2 <= best) {
      best = d2;
      best_index = k;
    }
  }
  return best_index;
}

TEST(PixelIndex, AgreesWithAScan) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < 300; ++i) pixels.emplace_back(u(rng), u(rng));
  pixels.push_back(pixels[5]);    // a tie: the higher index wins
  pixels.emplace_back(NAN, 4.0);  // matches nothing
  PixelIndex index;
  index.Build(pixels);
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector2d query(u(rng), u(rng));
    int count = 0, expected_count = 0;
    const int k = index.Nearest(query, 3.0, &count);
    EXPECT_EQ(k, Scan(pixels, query, 3.0, &expected_count));
    EXPECT_EQ(count, expected_count);
  }
  for (int q = 0; q < 2000; ++q) {  // radii across several rows of the index
    const Eigen::Vector2d query(u(rng), u(rng));
    const double radius = 0.2 * u(rng);
    int count = 0, expected_count = 0;
    EXPECT_EQ(index.Nearest(query, radius, &count), Scan(pixels, query, radius, &expected_count));
    EXPECT_EQ(count, expected_count);
  }
  int count = 0;
  EXPECT_EQ(index.Nearest(pixels[5], 0.5, &count), 300);
  EXPECT_EQ(count, 2);
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(-50.0, -50.0), 3.0), -1);
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(NAN, 5.0), 3.0, &count), -1);
  EXPECT_EQ(count, 0);
}

// Around gives Nearest's answer, and clearances that no pixel beats: the exact distance of the
// nearest pixel (and of the nearest but the answer) when it lies within the search radius, the
// search radius otherwise.
TEST(PixelIndex, AroundAgreesWithAScan) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<Eigen::Vector2d> pixels;
  for (int i = 0; i < 200; ++i) pixels.emplace_back(u(rng), u(rng));
  pixels.push_back(pixels[7]);     // a tie: the other pixel is as near as the answer
  pixels.emplace_back(NAN, 40.0);  // matches nothing
  PixelIndex index;
  index.Build(pixels);
  for (int q = 0; q < 3000; ++q) {
    const Eigen::Vector2d query = q == 0 ? pixels[7] : Eigen::Vector2d(u(rng), u(rng));
    const double radius = q % 3 == 0 ? 2.0 : 0.1 * u(rng), search = radius + 0.05 * u(rng);
    const PixelIndex::Neighbourhood around = index.Around(query, radius, search);
    int expected_count = 0;
    const int expected = Scan(pixels, query, radius, &expected_count);
    ASSERT_EQ(around.nearest, expected);
    EXPECT_EQ(around.count, expected_count);
    double all = search, other = search;  // the scan's clearances
    for (int k = 0; k < static_cast<int>(pixels.size()); ++k) {
      if (!pixels[k].allFinite()) continue;
      const double d = (pixels[k] - query).norm();
      all = std::min(all, d);
      if (k != expected) other = std::min(other, d);
    }
    EXPECT_NEAR(std::sqrt(around.clearance2), all, 1e-12);
    EXPECT_NEAR(std::sqrt(around.clearance_other2), other, 1e-12);
  }
  EXPECT_EQ(index.Around(pixels[7], 0.5, 1.0).clearance_other2, 0.0);  // the tie
  // Nothing near, nothing indexed, nothing known.
  EXPECT_EQ(index.Around(Eigen::Vector2d(-50.0, -50.0), 2.0, 4.0).clearance2, 16.0);
  EXPECT_EQ(index.Around(Eigen::Vector2d(NAN, 5.0), 2.0, 4.0).clearance2, 0.0);
  EXPECT_EQ(index.Around(Eigen::Vector2d(5.0, 5.0), 2.0, 1.0).clearance2, 0.0);
  const std::vector<Eigen::Vector2d> none;
  index.Build(none);
  const PixelIndex::Neighbourhood empty = index.Around(Eigen::Vector2d(5.0, 5.0), 2.0, 4.0);
  EXPECT_EQ(empty.nearest, -1);
  EXPECT_EQ(empty.clearance_other2, 16.0);
}

// Queries whose radius ends exactly on a row's edge (rows of 8 px from the lowest pixel, y = 0
// here), pixels exactly at the radius, queries above and below every row, and an infinite radius:
// the rows a query reads are those a floor would give, so every answer is the scan's.
TEST(PixelIndex, RowEdgesAndUnboundedRadii) {
  std::vector<Eigen::Vector2d> pixels;
  for (int row = 0; row < 12; ++row)
    for (int x = 0; x < 5; ++x) pixels.emplace_back(3.0 * x, 8.0 * row + (x == 4 ? 7.5 : 0.0));
  PixelIndex index;
  index.Build(pixels);
  for (int edge = -3; edge <= 14; ++edge)
    for (const double radius : {0.5, 2.0, 4.0, 8.0, 12.5})
      for (const double sign : {-1.0, 1.0})
        for (const double x : {0.0, 1.5, 3.0, 12.0}) {
          const Eigen::Vector2d query(x, 8.0 * edge + sign * radius);
          int count = 0, expected_count = 0;
          const int expected = Scan(pixels, query, radius, &expected_count);
          EXPECT_EQ(index.Nearest(query, radius, &count), expected) << query.transpose();
          EXPECT_EQ(count, expected_count);
          const PixelIndex::Neighbourhood around = index.Around(query, radius, radius);
          EXPECT_EQ(around.nearest, expected) << query.transpose();
          EXPECT_EQ(around.count, expected_count);
        }
  int count = 0;
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(0.0, 0.0), INFINITY, &count),
            Scan(pixels, Eigen::Vector2d(0.0, 0.0), INFINITY, &count));
  EXPECT_EQ(count, static_cast<int>(pixels.size()));
  EXPECT_EQ(index.Around(Eigen::Vector2d(5.0, 1e9), 2.0, INFINITY).count, 0);
}

// Pixels spread far beyond an image (a diverged undistortion, a far reflection) and frames with
// no pixel at all.
TEST(PixelIndex, WideSpreadAndEmpty) {
  std::vector<Eigen::Vector2d> pixels = {{0.0, -1e7}, {10.0, 3.0}, {11.0, 3.5}, {0.0, 1e7}};
  PixelIndex index;
  index.Build(pixels);
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(10.6, 3.3), 1.0), 2);
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(0.0, 1e7 - 1.0), 2.0), 3);
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(0.0, -1e7), 0.0), 0);
  pixels.clear();
  index.Build(pixels);
  EXPECT_EQ(index.Nearest(Eigen::Vector2d(0.0, 0.0), 5.0), -1);
}

}  // namespace
}  // namespace hamilton
