// ProgressionFinder fed a take in chunks finds FindProgressionFrame's frame: from LASI's
// displacement (the btk-pig walk) and, for a take that does not travel, from the pelvis's first
// frame with its four markers.

#include "solve/progression_frame.h"

#include <gtest/gtest.h>

#include "core/io/c3d.h"
#include "tests/core/trajectories_testing.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

ProgressionFrame InChunks(const MarkerTrajectories& t, int chunk) {
  const MarkerIndex index(t);
  ProgressionFinder finder(index);
  for (int f = 0; f < t.num_frames; f += chunk)
    finder.Add(testing::Frames(t, f, std::min(chunk, t.num_frames - f)));
  return finder.Result();
}

void ExpectSame(const ProgressionFrame& a, const ProgressionFrame& b) {
  EXPECT_EQ(a.axes, b.axes);
  EXPECT_EQ(a.axis, b.axis);
  EXPECT_EQ(a.forward, b.forward);
  EXPECT_EQ(a.from_displacement, b.from_displacement);
}

TEST(ProgressionFinder, InChunksFindsTheWalksFrame) {
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const MarkerTrajectories walk = C3dToTrajectories(ReadC3d(motion_path));
  const ProgressionFrame whole = FindProgressionFrame(walk, MarkerIndex(walk));
  EXPECT_TRUE(whole.from_displacement);
  for (int chunk : {1, 50, walk.num_frames}) ExpectSame(InChunks(walk, chunk), whole);
}

TEST(ProgressionFinder, InChunksFindsThePelvissFrameOfATakeThatStaysPut) {
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"LASI", "RASI", "LPSI", "RPSI"};
  t.Resize(20);
  // Facing -Y; the four markers first together in frame 7 (LPSI missing before).
  for (int f = 0; f < 20; ++f) {
    t.Set(f, 0, Eigen::Vector3d(0.12, -0.1, 1.0), 0.0f);
    t.Set(f, 1, Eigen::Vector3d(-0.12, -0.1, 1.0), 0.0f);
    if (f >= 7) t.Set(f, 2, Eigen::Vector3d(0.05, 0.1, 1.02), 0.0f);
    t.Set(f, 3, Eigen::Vector3d(-0.05, 0.1, 1.02), 0.0f);
  }
  const ProgressionFrame whole = FindProgressionFrame(t, MarkerIndex(t));
  EXPECT_FALSE(whole.from_displacement);
  EXPECT_EQ(whole.axis, 1);
  EXPECT_FALSE(whole.forward);
  for (int chunk : {1, 3, 20}) ExpectSame(InChunks(t, chunk), whole);
}

}  // namespace
}  // namespace hamilton
