// AppendFrames: chunks joined are the take they were cut from; other labels are refused.
// TakeFirstFrames: cuts a take's first frames off, what is left and what is cut are its frames.

#include "core/trajectory_chunks.h"

#include <gtest/gtest.h>

#include "tests/core/trajectories_testing.h"

namespace hamilton {
namespace {

TEST(AppendFrames, ChunksJoinedAreTheTake) {
  const MarkerTrajectories t = testing::RandomTrajectories(4, 30, 9);
  MarkerTrajectories joined = testing::Frames(t, 0, 11);
  AppendFrames(testing::Frames(t, 11, 0), &joined);
  AppendFrames(testing::Frames(t, 11, 19), &joined);
  testing::ExpectSameTrajectories(joined, t);
}

TEST(AppendFrames, RefusesOtherLabels) {
  MarkerTrajectories take = testing::RandomTrajectories(4, 3, 9);
  EXPECT_THROW(AppendFrames(testing::RandomTrajectories(3, 3, 9), &take), std::invalid_argument);
}

TEST(TakeFirstFrames, CutsTheFirstFramesOff) {
  const MarkerTrajectories t = testing::RandomTrajectories(4, 30, 9);
  MarkerTrajectories rest = t;
  testing::ExpectSameTrajectories(TakeFirstFrames(0, &rest), testing::Frames(t, 0, 0));
  testing::ExpectSameTrajectories(TakeFirstFrames(11, &rest), testing::Frames(t, 0, 11));
  testing::ExpectSameTrajectories(rest, testing::Frames(t, 11, 19));
  testing::ExpectSameTrajectories(TakeFirstFrames(19, &rest), testing::Frames(t, 11, 19));
  EXPECT_EQ(rest.num_frames, 0);
  EXPECT_THROW(TakeFirstFrames(1, &rest), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
