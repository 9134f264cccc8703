// The calibration and capture takes: what each camera reports agrees with the truth within the
// injected noise, and the visibility rules hold.
#include <cmath>

#include <gtest/gtest.h>

#include "synthetic/board_take.h"
#include "synthetic/capture.h"
#include "synthetic/motion.h"
#include "synthetic/rig_generator.h"
#include "synthetic/synthetic_session.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// RMS of a Gaussian sample of n values with standard deviation sigma: within about
// sigma * 3 / sqrt(2 n) of sigma (three standard errors).
double RmsTolerance(double sigma, size_t n) { return sigma * 3.0 / std::sqrt(2.0 * n); }

TEST(SyntheticBoardTake, CornersAgreeWithTheBoardWithinTheNoise) {
  const Rig rig = GenerateSyntheticRig({}, 1);
  const BoardConfig board = SyntheticSessionOptions::DefaultSyntheticBoard();
  BoardTakeOptions options;
  const BoardTake take = GenerateBoardTake(rig, board, options, 1);
  ASSERT_EQ(take.world_from_board.size(), 200u);
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  double sum2 = 0.0;
  size_t n = 0;
  std::vector<int> frames_seen(rig.cameras.size(), 0);
  std::vector<int> cameras_per_frame(options.num_frames, 0);
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    const Camera& camera = rig.cameras[c];
    ASSERT_EQ(take.corners[c].frames.size(), 200u);
    for (int f = 0; f < options.num_frames; ++f) {
      const auto& seen = take.corners[c].frames[f];
      if (seen.empty()) continue;
      EXPECT_GE(static_cast<int>(seen.size()), options.min_corners);
      ++frames_seen[c];
      ++cameras_per_frame[f];
      const Rigid3d& world_from_board = take.world_from_board[f];
      const Eigen::Vector3d normal = -(world_from_board.rotation * Eigen::Vector3d::UnitZ());
      for (const CornerObservation& o : seen) {
        const Eigen::Vector3d p = world_from_board * corners[o.corner_id];
        EXPECT_GT(normal.dot(camera.CenterInWorld() - p), 0.0) << "seen from behind";
        const Eigen::Vector2d truth = *camera.Project(p);
        sum2 += (o.pixel - truth).squaredNorm();
        n += 2;
      }
    }
  }
  const double rms = std::sqrt(sum2 / n);
  std::printf("corner noise RMS %.4f px over %zu coordinates; frames seen per camera:", rms, n);
  for (int s : frames_seen) std::printf(" %d", s);
  int multi = 0;
  for (int k : cameras_per_frame) multi += k >= 2 ? 1 : 0;
  std::printf("; frames seen by >= 2 cameras %d of %d\n", multi, options.num_frames);
  EXPECT_NEAR(rms, options.noise_px, RmsTolerance(options.noise_px, n));
  for (int s : frames_seen) EXPECT_GT(s, options.num_frames / 5);
  EXPECT_GT(multi, options.num_frames * 3 / 4);
}

TEST(SyntheticBoardTake, FloorViewSetsTheWorldFrame) {
  const Rig rig = GenerateSyntheticRig({}, 2);
  const BoardConfig board = SyntheticSessionOptions::DefaultSyntheticBoard();
  BoardTakeOptions options;
  options.noise_px = 0.0;
  const BoardTake floor = GenerateFloorView(rig, board, options, 2);
  ASSERT_EQ(floor.world_from_board.size(), 1u);
  const std::vector<Eigen::Vector3d> corners = board.CornersInBoard();
  int cameras = 0;
  for (size_t c = 0; c < rig.cameras.size(); ++c) {
    ASSERT_EQ(floor.corners[c].frames.size(), 1u);
    if (floor.corners[c].frames[0].empty()) continue;
    ++cameras;
    for (const CornerObservation& o : floor.corners[c].frames[0]) {
      // Corner (x, y, 0) of the board lies at world (x, -y, 0).
      const Eigen::Vector3d b = corners[o.corner_id];
      const Eigen::Vector2d truth = *rig.cameras[c].Project(Eigen::Vector3d(b.x(), -b.y(), 0.0));
      EXPECT_LT((o.pixel - truth).norm(), 1e-9);
    }
  }
  EXPECT_EQ(cameras, 8);
}

TEST(SyntheticBoardTake, BoardSeenFromBehindIsNotDetected) {
  const Rig rig = GenerateSyntheticRig({}, 3);
  const BoardConfig board = SyntheticSessionOptions::DefaultSyntheticBoard();
  // The floor board seen from below: a camera under the floor sees its back.
  Camera below = rig.cameras[0];
  below.cam_from_world = LookAt(Eigen::Vector3d(0.4, -0.3, -3.0), Eigen::Vector3d(0.4, -0.3, 0.0));
  EXPECT_TRUE(VisibleCorners(below, board, WorldFromFloorBoard(), {}).empty());
  Camera above = below;
  above.cam_from_world = LookAt(Eigen::Vector3d(0.4, -0.25, 3.0), Eigen::Vector3d(0.4, -0.3, 0.0));
  EXPECT_EQ(VisibleCorners(above, board, WorldFromFloorBoard(), {}).size(), 35u);
}

struct CaptureFixture {
  Rig rig;
  Humanoid humanoid;
  std::vector<SkeletonPose> poses;
  CaptureFixture(int frames, double rate) {
    rig = GenerateSyntheticRig({}, 5);
    WalkOptions walk;
    HumanoidOptions options;
    options.root_xy = WalkStartXy(walk);
    humanoid = MakeHumanoid(options);
    poses = GenerateWalk(humanoid, walk, rate, frames);
  }
};

TEST(SyntheticCapture, CentroidsAgreeWithTheProjectedTruth) {
  const CaptureFixture scene(360, 240.0);
  CaptureOptions options;
  const CaptureTake take = GenerateCaptureTake(scene.rig, scene.humanoid, scene.poses, options, 5);
  const auto positions = MarkerPositionsOverTake(scene.humanoid.skeleton, scene.poses);
  double sum2 = 0.0;
  size_t n = 0, merged = 0;
  for (size_t c = 0; c < scene.rig.cameras.size(); ++c) {
    const Camera& camera = scene.rig.cameras[c];
    for (int f = 0; f < take.num_frames; ++f) {
      const auto& rows = take.centroids[c].frames[f];
      ASSERT_EQ(rows.size(), take.source[c][f].size());
      for (size_t r = 0; r < rows.size(); ++r) {
        const int m = take.source[c][f][r];
        EXPECT_TRUE(camera.InImage(rows[r].pixel));
        EXPECT_GT(rows[r].radius, 0.5);
        EXPECT_LT(rows[r].radius, 6.0);
        if (m == kMergedCentroid) ++merged;
        if (m < 0) continue;
        const Eigen::Vector3d in_cam = camera.cam_from_world * positions[f][m];
        EXPECT_NEAR(rows[r].radius, camera.fx() * options.marker_radius_m / in_cam.z(), 1e-9);
        sum2 += (rows[r].pixel - *camera.Project(positions[f][m])).squaredNorm();
        n += 2;
      }
    }
  }
  const double rms = std::sqrt(sum2 / n);
  std::printf(
      "centroid noise RMS %.4f px over %zu coordinates (injected %.2f), %zu merged blobs, "
      "seen by >= 2 cameras %.2f %%, >= 3 %.2f %%\n",
      rms, n, options.noise_px, merged, 100.0 * take.ShareSeenBy(2), 100.0 * take.ShareSeenBy(3));
  EXPECT_NEAR(rms, options.noise_px, RmsTolerance(options.noise_px, n));
  EXPECT_GT(take.ShareSeenBy(2), 0.97);
}

TEST(SyntheticCapture, OcclusionHidesMarkersInRuns) {
  const CaptureFixture scene(480, 240.0);
  CaptureOptions options;
  options.self_occlusion = false;
  options.merge_distance_px = 0.0;
  options.dropout_share = 0.2;
  options.dropout_mean_run_frames = 20.0;
  CaptureOptions none = options;
  none.dropout_share = 0.0;
  const CaptureTake with = GenerateCaptureTake(scene.rig, scene.humanoid, scene.poses, options, 9);
  const CaptureTake without = GenerateCaptureTake(scene.rig, scene.humanoid, scene.poses, none, 9);
  // Share hidden and mean run length over every marker-camera pair visible without dropout.
  size_t visible = 0, hidden = 0, runs = 0;
  for (size_t c = 0; c < scene.rig.cameras.size(); ++c) {
    for (int m = 0; m < with.num_markers; ++m) {
      bool in_run = false;
      for (int f = 0; f < with.num_frames; ++f) {
        auto has = [&](const CaptureTake& t) {
          for (int s : t.source[c][f])
            if (s == m) return true;
          return false;
        };
        if (!has(without)) continue;
        ++visible;
        const bool gone = !has(with);
        hidden += gone ? 1 : 0;
        if (gone && !in_run) ++runs;
        in_run = gone;
      }
    }
  }
  const double share = static_cast<double>(hidden) / visible;
  const double mean_run = static_cast<double>(hidden) / runs;
  std::printf("dropout: hidden share %.3f (asked 0.2), mean run %.1f frames (asked 20)\n", share,
              mean_run);
  EXPECT_NEAR(share, 0.2, 0.03);
  EXPECT_NEAR(mean_run, 20.0, 4.0);
}

TEST(SyntheticCapture, SelfOcclusionHidesTheBack) {
  const CaptureFixture scene(1, 240.0);  // the T-pose, facing +Y
  CaptureOptions options;
  options.dropout_share = 0.0;
  options.noise_px = 0.0;
  // A camera straight in front of the subject at chest height cannot see T10 or the PSIS markers.
  Rig rig;
  rig.cameras.push_back(scene.rig.cameras[0]);
  const Eigen::Vector3d chest = scene.poses[0].root_translation + Eigen::Vector3d(0, 0, 0.3);
  rig.cameras[0].cam_from_world = LookAt(chest + Eigen::Vector3d(0, 4, 0), chest);
  const CaptureTake take = GenerateCaptureTake(rig, scene.humanoid, scene.poses, options, 1);
  std::vector<bool> seen(take.num_markers, false);
  for (int s : take.source[0][0])
    if (s >= 0) seen[s] = true;
  const Skeleton& skeleton = scene.humanoid.skeleton;
  for (const char* back : {"T10", "LPSI", "RPSI", "RBAK", "LBHD"})
    EXPECT_FALSE(seen[*skeleton.FindMarker(back)]) << back;
  for (const char* front : {"STRN", "CLAV", "LASI", "RASI", "LFHD", "RFHD"})
    EXPECT_TRUE(seen[*skeleton.FindMarker(front)]) << front;
}

TEST(SyntheticCapture, NearbyBlobsMerge) {
  const CaptureFixture scene(1, 240.0);
  CaptureOptions options;
  options.dropout_share = 0.0;
  options.self_occlusion = false;
  options.noise_px = 0.0;
  options.merge_distance_px = 2000.0;  // everything merges into one centroid per camera
  const CaptureTake take = GenerateCaptureTake(scene.rig, scene.humanoid, scene.poses, options, 1);
  for (size_t c = 0; c < scene.rig.cameras.size(); ++c) {
    ASSERT_EQ(take.centroids[c].frames[0].size(), 1u);
    EXPECT_EQ(take.source[c][0][0], kMergedCentroid);
  }
  EXPECT_EQ(take.ShareSeenBy(1), 0.0);
}

TEST(SyntheticCapture, GhostsAreAdded) {
  const CaptureFixture scene(100, 240.0);
  CaptureOptions options;
  options.ghosts_per_frame = 2.0;
  const CaptureTake take = GenerateCaptureTake(scene.rig, scene.humanoid, scene.poses, options, 1);
  size_t ghosts = 0;
  for (const auto& camera : take.source)
    for (const auto& frame : camera)
      for (int s : frame) ghosts += s == kGhostCentroid ? 1 : 0;
  const double per_frame = static_cast<double>(ghosts) / (100.0 * scene.rig.cameras.size());
  EXPECT_NEAR(per_frame, 2.0, 0.25);
}

}  // namespace
}  // namespace hamilton
