#include "solve/solve_session.h"

#include <fstream>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/c3d.h"
#include "core/io/text_io.h"
#include "core/io/trc.h"
#include "tests/core/text_io_test_util.h"
#include "tests/solve/solve_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(SolveSession, ReadsTheSessionAndWritesJointsAndBvh) {
  const std::filesystem::path dir = testing::TempDir();
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(61);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 60, rng);
  WriteSkeletonToml(dir / "skeleton.toml", skeleton);
  std::filesystem::create_directories(dir / "results");
  WriteTrc(dir / "results" / "markers.trc", testing::Trajectories(skeleton, truth, rng));

  const SolveSessionSummary summary = SolveSession(dir);
  EXPECT_EQ(summary.markers_path, dir / "results" / "markers.trc");
  EXPECT_EQ(summary.solve.solved_frames, 60);
  EXPECT_LT(summary.solve.marker_rmse_mm, 0.1);

  const JointsTake joints = ReadJointsCsv(dir / "results" / "joints.csv");
  ASSERT_EQ(joints.poses.size(), 60u);
  ASSERT_EQ(joints.segments.size(), skeleton.segments.size());
  for (size_t f = 0; f < 60; ++f) {
    EXPECT_LT((joints.poses[f].root_translation - truth[f].root_translation).norm(), 1e-4);
    EXPECT_LT(testing::AngleBetween(joints.poses[f].rotations[0], truth[f].rotations[0]), 1e-3);
  }

  const BvhMotion bvh = ReadBvh(dir / "results" / "motion.bvh");
  ASSERT_EQ(bvh.num_frames(), 60);
  EXPECT_NEAR(bvh.frame_time_s, 1.0 / 240.0, 1e-9);
  // The pelvis (BVH root) in centimetres, Y up.
  const Eigen::Vector3d root_cm = BvhJointPositions(bvh, 10)[0];
  const Eigen::Vector3d expected = 100.0 * (BvhFromWorld() * joints.poses[10].root_translation);
  EXPECT_LT((root_cm - expected).norm(), 1e-4);
}

TEST(SolveSession, PrefersTheC3d) {
  const std::filesystem::path dir = testing::TempDir();
  const Skeleton skeleton = testing::TestSkeleton();
  std::mt19937 rng(62);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 20, rng);
  WriteSkeletonToml(dir / "skeleton.toml", skeleton);
  std::filesystem::create_directories(dir / "results");
  WriteC3dTrajectories(dir / "results" / "markers.c3d",
                       testing::Trajectories(skeleton, truth, rng));
  MarkerTrajectories wrong = testing::Trajectories(skeleton, truth, rng);
  for (Eigen::Vector3d& p : wrong.positions) p += Eigen::Vector3d(1.0, 0.0, 0.0);
  WriteTrc(dir / "results" / "markers.trc", wrong);
  SolveSessionOptions options;
  options.write_bvh = false;
  const SolveSessionSummary summary = SolveSession(dir, options);
  EXPECT_EQ(summary.markers_path, dir / "results" / "markers.c3d");
  EXPECT_TRUE(summary.bvh_path.empty());
  const JointsTake joints = ReadJointsCsv(dir / "results" / "joints.csv");
  // C3D stores float millimetres: ~1e-4 mm.
  for (size_t f = 0; f < truth.size(); ++f)
    EXPECT_LT((joints.poses[f].root_translation - truth[f].root_translation).norm(), 1e-4);
}

TEST(SolveSession, NamesWhatIsMissing) {
  const std::filesystem::path dir = testing::TempDir();
  try {
    SolveSession(dir);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("skeleton.toml"), std::string::npos) << e.what();
  }
  WriteSkeletonToml(dir / "skeleton.toml", testing::TestSkeleton());
  try {
    SolveSession(dir);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("markers.c3d"), std::string::npos) << e.what();
  }
}

TEST(SolveSession, RefusesMarkersThatMatchNoSkeletonLabel) {
  const std::filesystem::path dir = testing::TempDir();
  const Skeleton skeleton = testing::TestSkeleton();
  WriteSkeletonToml(dir / "skeleton.toml", skeleton);
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A", "B", "C", "D"};
  t.Resize(3);
  for (int f = 0; f < 3; ++f)
    for (int m = 0; m < 4; ++m) t.Set(f, m, Eigen::Vector3d(m, f, 1.0), 0.0f);
  std::filesystem::create_directories(dir / "results");
  WriteTrc(dir / "results" / "markers.trc", t);
  EXPECT_THROW(SolveSession(dir), InputError);
  // Nothing written: the streaming writers' temporary files are gone too.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "results"),
                          std::filesystem::directory_iterator()),
            1);
}

// A noisy 50-frame take whose first frames and a stretch in the middle have no markers (the warm
// start, the held poses and the lead-in all cross chunk boundaries), labels prefixed by `prefix`.
MarkerTrajectories TakeWithGaps(const Skeleton& skeleton, const std::string& prefix = "") {
  std::mt19937 rng(64);
  const std::vector<SkeletonPose> truth = testing::SmoothMotion(skeleton, 50, rng);
  MarkerTrajectories t = testing::Trajectories(skeleton, truth, rng, 0.0005);
  for (int f : {0, 1, 2, 20, 21, 22})
    for (int m = 0; m < t.num_markers(); ++m) t.Set(f, m, Eigen::Vector3d::Constant(NAN), -1.0f);
  for (std::string& label : t.labels) label = prefix + label;
  return t;
}

// joints.csv and motion.bvh of `solve` with chunks of 7 frames and with the whole take in one.
void ExpectChunkedBytesAreWholeBytes(
    const std::filesystem::path& out_dir,
    const std::function<SolveSessionSummary(const SolveSessionOptions&)>& solve) {
  SolveSessionOptions whole, chunked;
  whole.chunk_frames = 1 << 20;
  chunked.chunk_frames = 7;
  const SolveSessionSummary a = solve(whole);
  const std::string joints = testing::ReadText(out_dir / "joints.csv"),
                    bvh = testing::ReadText(out_dir / "motion.bvh");
  const SolveSessionSummary b = solve(chunked);
  EXPECT_EQ(a.solve.solved_frames, 50 - 6);
  EXPECT_EQ(b.solve.solved_frames, a.solve.solved_frames);
  EXPECT_EQ(b.solve.marker_rmse_mm, a.solve.marker_rmse_mm);
  EXPECT_EQ(testing::ReadText(out_dir / "joints.csv"), joints);
  EXPECT_EQ(testing::ReadText(out_dir / "motion.bvh"), bvh);
  EXPECT_EQ(ReadJointsCsv(out_dir / "joints.csv").poses.size(), 50u);
  EXPECT_EQ(ReadBvh(out_dir / "motion.bvh").num_frames(), 50);
}

TEST(SolveSession, ChunkedGivesTheWholeTakesBytesFromC3dAndTrc) {
  const std::filesystem::path dir = testing::TempDir();
  const Skeleton skeleton = testing::TestSkeleton();
  WriteSkeletonToml(dir / "skeleton.toml", skeleton);
  WriteC3dTrajectories(dir / "results" / "markers.c3d", TakeWithGaps(skeleton));
  const auto solve = [&](const SolveSessionOptions& o) { return SolveSession(dir, o); };
  ExpectChunkedBytesAreWholeBytes(dir / "results", solve);
  std::filesystem::remove(dir / "results" / "markers.c3d");
  WriteTrc(dir / "results" / "markers.trc", TakeWithGaps(skeleton));
  ExpectChunkedBytesAreWholeBytes(dir / "results", solve);
}

TEST(SolveSession, ChunkedGivesTheWholeTakesBytesForOneSubjectOfSeveral) {
  const std::filesystem::path dir = testing::TempDir();
  const Skeleton skeleton = testing::TestSkeleton();
  WriteSkeletonToml(dir / "s1.toml", skeleton);
  WriteC3dTrajectories(dir / "results" / "markers.c3d", TakeWithGaps(skeleton, "S1:"));
  const auto solve = [&](const SolveSessionOptions& o) {
    return SolveSessionSubject(dir, dir / "s1.toml", "S1", dir / "results" / "s1", o);
  };
  ExpectChunkedBytesAreWholeBytes(dir / "results" / "s1", solve);
}

TEST(SolveSessionOptions, ChunkFramesMustBePositive) {
  SolveSessionOptions options;
  EXPECT_EQ(options.Check(), "");
  options.chunk_frames = 0;
  EXPECT_NE(options.Check(), "");
}

}  // namespace
}  // namespace hamilton
