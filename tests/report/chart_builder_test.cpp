// ChartBuilder: every frame of a short take; the min/max envelope of a long one, checked against
// a brute-force envelope of random series.
#include "report/chart_builder.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "report/charts.h"

namespace hamilton::report {
namespace {

bool SameFloats(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

// The envelope as the header states it, by brute force over each span.
std::vector<float> BruteEnvelope(const std::vector<float>& values, int max_points) {
  const int frames = static_cast<int>(values.size());
  if (frames <= max_points) return values;
  const int step = FramesPerBin(frames, max_points / 2);
  std::vector<float> out;
  for (int begin = 0; begin < frames; begin += step) {
    int lo = -1, hi = -1;
    for (int f = begin; f < std::min(frames, begin + step); ++f) {
      if (!std::isfinite(values[f])) continue;
      if (lo < 0 || values[f] < values[lo]) lo = f;
      if (hi < 0 || values[f] > values[hi]) hi = f;
    }
    const float nan = std::numeric_limits<float>::quiet_NaN();
    if (lo < 0) {
      out.insert(out.end(), {nan, nan});
    } else {
      out.push_back(values[std::min(lo, hi)]);
      out.push_back(values[std::max(lo, hi)]);
    }
  }
  return out;
}

TEST(ChartBuilder, MatchesABruteForceEnvelopeOnRandomSeries) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> value(-100.0f, 100.0f);
  std::uniform_int_distribution<int> frames_of(0, 5000), points_of(10, 600), percent(0, 99);
  for (int trial = 0; trial < 200; ++trial) {
    const int frames = frames_of(rng), max_points = points_of(rng);
    const int nan_percent = percent(rng);
    std::vector<float> values(frames);
    for (float& v : values)
      v = percent(rng) < nan_percent ? std::numeric_limits<float>::quiet_NaN() : value(rng);
    ChartBuilder builder("t", "mm", 240.0, frames, max_points, {"a"});
    for (int f = 0; f < frames; ++f) builder.Add(0, f, values[f]);
    const Chart chart = builder.Finish();
    const std::vector<float> expected = BruteEnvelope(values, max_points);
    ASSERT_LE(static_cast<int>(chart.time_s.size()), std::max(max_points, 0)) << trial;
    ASSERT_EQ(chart.time_s.size(), expected.size()) << trial;
    ASSERT_TRUE(SameFloats(chart.series[0], expected))
        << "trial " << trial << ", " << frames << " frames, " << max_points << " points";
  }
}

TEST(ChartBuilder, AShortTakeKeepsEveryFrameAtItsTime) {
  ChartBuilder builder("t", "deg", 100.0, 3, 10, {"x", "y"});
  builder.Add(0, 0, 1.0f);
  builder.Add(1, 2, 2.0f);
  builder.Add(1, 7, 5.0f);  // outside the take: ignored
  const Chart chart = builder.Finish();
  ASSERT_EQ(chart.time_s, (std::vector<float>{0.0f, 0.01f, 0.02f}));
  EXPECT_FLOAT_EQ(chart.series[0][0], 1.0f);
  EXPECT_TRUE(std::isnan(chart.series[0][1]));
  EXPECT_FLOAT_EQ(chart.series[1][2], 2.0f);
}

TEST(EnvelopeNote, SaysNothingBelowTheBudgetAndTheSpanAbove) {
  EXPECT_EQ(EnvelopeNote(2000, 2000, 240.0), "");
  const std::string note = EnvelopeNote(144000, 2000, 240.0);
  EXPECT_NE(note.find("each span of 144 frames (0.6 s)"), std::string::npos) << note;
}

}  // namespace
}  // namespace hamilton::report
