#include "report/track_codec.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace hamilton::report {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Tracks {
  int frames = 0, points = 0;
  std::vector<float> positions, residuals;
};

// A random walk per point with missing and filled samples, seed fixed.
Tracks RandomTracks(int frames, int points) {
  std::mt19937 random(7);
  std::normal_distribution<float> step(0.0f, 0.003f);
  std::uniform_real_distribution<float> residual(0.01f, 2.0f);
  Tracks t{frames, points, {}, {}};
  std::vector<float> at(3 * points, 1.0f);
  for (int f = 0; f < frames; ++f)
    for (int p = 0; p < points; ++p) {
      for (int k = 0; k < 3; ++k) at[3 * p + k] += step(random);
      const bool missing = (f + 5 * p) % 17 < 3;
      for (int k = 0; k < 3; ++k) t.positions.push_back(missing ? kNaN : at[3 * p + k] - 2.0f * k);
      t.residuals.push_back(missing ? -1.0f : (f % 11 == 0 ? 0.0f : residual(random)));
    }
  return t;
}

TEST(TrackCodec, RoundTripsPositionsToHalfAStepAndKeepsEveryCode) {
  const Tracks t = RandomTracks(300, 7);
  const TrackCodecOptions options;
  int64_t checksum = 0;
  const std::vector<uint8_t> encoded =
      EncodeTracks(t.positions, t.residuals, t.frames, t.points, options, &checksum);
  std::vector<float> positions, residuals;
  DecodeTracks(encoded, t.frames, t.points, true, options, &positions, &residuals);
  ASSERT_EQ(positions.size(), t.positions.size());
  int64_t sum = 0;
  for (size_t i = 0; i < positions.size(); ++i) {
    ASSERT_EQ(std::isnan(positions[i]), std::isnan(t.positions[i])) << i;
    if (std::isnan(t.positions[i])) continue;
    // Half a step, plus float rounding of metres near 5 m.
    EXPECT_NEAR(positions[i], t.positions[i], 0.5 * options.step_m + 1e-6) << i;
    sum += std::llround(positions[i] / options.step_m);
  }
  EXPECT_EQ(sum, checksum);
  for (size_t i = 0; i < residuals.size(); ++i) {
    const float r = t.residuals[i];
    if (r <= 0.0f) {
      EXPECT_EQ(residuals[i], r) << i;  // missing (-1) and filled (0) exactly
    } else {
      EXPECT_GT(residuals[i], 0.0f) << i;  // a measured sample never reads back as filled
      EXPECT_NEAR(residuals[i], r, 0.5 * options.residual_step_mm + 1e-6) << i;
    }
  }
}

TEST(TrackCodec, WithoutResidualsAPointIsPresentWhereFinite) {
  const std::vector<float> positions = {0.1f, 0.2f, 0.3f, kNaN, kNaN, kNaN, -0.5f, 0.0f, 2.0f};
  std::vector<float> back, residuals;
  DecodeTracks(EncodeTracks(positions, {}, 3, 1), 3, 1, false, {}, &back, &residuals);
  EXPECT_TRUE(residuals.empty());
  EXPECT_NEAR(back[0], 0.1f, 1e-6);
  EXPECT_TRUE(std::isnan(back[3]));
  EXPECT_NEAR(back[6], -0.5f, 1e-6);
  EXPECT_NEAR(back[8], 2.0f, 1e-6);
}

TEST(TrackCodec, IsSmallForSmoothMotion) {
  // 240 Hz, a marker moving at about 1 m/s: far below the 16 bytes a sample of Float32 base64
  // takes.
  const int frames = 2400;
  std::vector<float> positions, residuals;
  for (int f = 0; f < frames; ++f) {
    const float t = f / 240.0f;
    positions.insert(positions.end(), {std::sin(t), std::cos(t), 1.0f + 0.1f * std::sin(5 * t)});
    residuals.push_back(0.4f);
  }
  const std::vector<uint8_t> encoded = EncodeTracks(positions, residuals, frames, 1);
  EXPECT_LT(encoded.size(), 4u * frames) << encoded.size() << " bytes";
}

TEST(TrackCodec, RefusesMismatchedArraysAndBadStreams) {
  EXPECT_THROW(EncodeTracks(std::vector<float>(5), {}, 2, 1), std::invalid_argument);
  std::vector<uint8_t> encoded = EncodeTracks(std::vector<float>(6, 0.5f), {}, 2, 1);
  encoded.resize(encoded.size() / 2);
  std::vector<float> positions, residuals;
  EXPECT_THROW(DecodeTracks(encoded, 2, 1, false, {}, &positions, &residuals), std::runtime_error);
  TrackCodecOptions options;
  EXPECT_EQ(options.Check(), "");
  options.zlib_level = 0;
  EXPECT_NE(options.Check().find("zlib_level"), std::string::npos);
}

}  // namespace
}  // namespace hamilton::report
