// One- and two-marker wands (calib/wand/short_wand.h): the wand is the frame's only blobs, and a
// two-marker wand's ends are put in one order across cameras by epipolar geometry, except when the
// wand lies in an epipolar plane and the two orders cannot be told apart; a one-marker wand's
// points are found again beside spurious blobs once the cameras are calibrated.
#include <random>

#include <gtest/gtest.h>

#include "calib/wand/short_wand.h"
#include "tests/calib/rig_fixture.h"

namespace hamilton {
namespace {

Camera RingCamera(const std::string& name, double angle) {
  Eigen::Matrix3d K;
  K << 1150.0, 0.0, 639.5, 0.0, 1150.0, 511.5, 0.0, 0.0, 1.0;
  const Eigen::Vector3d center(4.0 * std::cos(angle), 4.0 * std::sin(angle), 2.5);
  return MakeCamera(name, 1280, 1024, K, {-0.1, 0.02, 0.0, 0.0},
                    testing::LookAt(center, Eigen::Vector3d(0.0, 0.0, 1.0)));
}

std::vector<Camera> Ring(int n) {
  std::vector<Camera> cameras;
  for (int c = 0; c < n; ++c)
    cameras.push_back(RingCamera("cam_" + std::to_string(c), 2.0 * M_PI * c / n));
  return cameras;
}

Centroid Blob(double x, double y) {
  Centroid c;
  c.pixel = Eigen::Vector2d(x, y);
  return c;
}

std::vector<Eigen::Vector2d> Project(const Camera& camera, const Eigen::Vector3d& p0,
                                     const Eigen::Vector3d& p1) {
  return {*camera.Project(p0), *camera.Project(p1)};
}

TEST(ShortWand, TheWandIsTheFramesOnlyBlobs) {
  const WandIdentificationOptions options;  // min_length_px 12
  EXPECT_TRUE(IdentifyShortWand({Blob(10, 10)}, 1, options).has_value());
  EXPECT_FALSE(IdentifyShortWand({}, 1, options).has_value());
  EXPECT_FALSE(IdentifyShortWand({Blob(10, 10), Blob(40, 40)}, 1, options).has_value());
  const auto two = IdentifyShortWand({Blob(10, 10), Blob(40, 40)}, 2, options);
  ASSERT_TRUE(two.has_value());
  EXPECT_EQ((*two)[1], Eigen::Vector2d(40, 40));
  EXPECT_FALSE(IdentifyShortWand({Blob(10, 10), Blob(15, 10)}, 2, options).has_value());  // short
  EXPECT_FALSE(
      IdentifyShortWand({Blob(10, 10), Blob(40, 40), Blob(90, 9)}, 2, options).has_value());
  EXPECT_THROW(IdentifyShortWand({Blob(1, 1), Blob(2, 2), Blob(3, 3)}, 3, options),
               std::invalid_argument);
}

TEST(ShortWand, EndsAreSwappedWhenTheyDisagree) {
  const std::vector<Camera> cameras = Ring(2);
  const Rigid3d b_from_a = cameras[1].cam_from_world * cameras[0].cam_from_world.Inverse();
  const Eigen::Matrix3d E = EssentialMatrix(b_from_a);
  const Eigen::Vector3d p0(0.1, -0.2, 1.1), p1 = p0 + 0.5 * Eigen::Vector3d(0.6, 0.0, 0.8);
  const auto a = Project(cameras[0], p0, p1);
  const auto b = Project(cameras[1], p0, p1);
  EXPECT_EQ(EndsSwapped(cameras[0], cameras[1], E, a, b, 4.0), std::optional<bool>(false));
  EXPECT_EQ(EndsSwapped(cameras[0], cameras[1], E, a, {b[1], b[0]}, 4.0),
            std::optional<bool>(true));
  // A wand in the epipolar plane through p0: both orders satisfy the epipolar constraint.
  const Eigen::Vector3d baseline =
      (cameras[1].CenterInWorld() - cameras[0].CenterInWorld()).normalized();
  const Eigen::Vector3d q1 = p0 + 0.5 * baseline;
  EXPECT_FALSE(EndsSwapped(cameras[0], cameras[1], E, Project(cameras[0], p0, q1),
                           Project(cameras[1], p0, q1), 4.0)
                   .has_value());
}

// Sightings in random order, with 0.2 px of noise: after the ordering every camera's first end is
// the reference camera's first end (the same 3D marker), and few frames are dropped.
TEST(ShortWand, OneOrderAcrossTheRig) {
  const std::vector<Camera> cameras = Ring(5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> position(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.2);
  std::bernoulli_distribution coin(0.5);
  const int num_frames = 200;
  WandSightings sightings(cameras.size());
  std::vector<std::vector<Eigen::Vector3d>> truth;  // [frame]: the two ends
  for (int f = 0; f < num_frames; ++f) {
    const Eigen::Vector3d p0(position(rng), position(rng), 1.0 + 0.5 * position(rng));
    const Eigen::Vector3d u =
        Eigen::Vector3d(position(rng), position(rng), position(rng)).normalized();
    truth.push_back({p0, p0 + 0.5 * u});
    for (size_t c = 0; c < cameras.size(); ++c) {
      std::vector<Eigen::Vector2d> ends = Project(cameras[c], truth[f][0], truth[f][1]);
      for (Eigen::Vector2d& e : ends) e += Eigen::Vector2d(noise(rng), noise(rng));
      if (coin(rng)) std::swap(ends[0], ends[1]);
      sightings[c].emplace(f, ends);
    }
  }
  const std::vector<bool> active(cameras.size(), true);
  const WandSightings ordered = OrderTwoMarkerSightings(cameras, active, sightings, 4.0);
  int kept = 0;
  for (int f = 0; f < num_frames; ++f) {
    // The reference camera (camera 0 sees every frame) decides which 3D end is "first".
    const Eigen::Vector2d first0 = ordered[0].at(f)[0];
    const int first = (first0 - *cameras[0].Project(truth[f][0])).norm() < 2.0 ? 0 : 1;
    for (size_t c = 1; c < cameras.size(); ++c) {
      const auto it = ordered[c].find(f);
      if (it == ordered[c].end()) continue;
      ++kept;
      EXPECT_LT((it->second[0] - *cameras[c].Project(truth[f][first])).norm(), 2.0)
          << "camera " << c << " frame " << f;
    }
  }
  EXPECT_GT(kept, 0.9 * num_frames * (cameras.size() - 1));
}

// Three cameras, three points (frames 0, 1, 2 of the takes): frame 0 has a spurious blob far from
// the marker in camera 0 (the marker is found), frame 1 one within twice the radius in camera 0
// (ambiguous: camera 0 drops it, the others keep it), frame 2 the marker 1.5 radii off in cameras
// 1 and 2 (beyond the radius: only camera 0 sees it, so the point is left out).
TEST(ShortWand, OneMarkerPointsAreFoundAgainBesideSpuriousBlobs) {
  const std::vector<Camera> cameras = Ring(3);
  const std::vector<WandPose> points = {
      {Eigen::Vector3d(0.1, 0.2, 1.0), Eigen::Vector3d::UnitX()},
      {Eigen::Vector3d(-0.3, 0.1, 1.4), Eigen::Vector3d::UnitX()},
      {Eigen::Vector3d(0.2, -0.2, 0.8), Eigen::Vector3d::UnitX()}};
  const double radius = 1.0;
  std::vector<CameraCentroids> takes(3);
  for (int c = 0; c < 3; ++c) {
    takes[c].frames.resize(3);
    for (int f = 0; f < 3; ++f) {
      Eigen::Vector2d pixel = *cameras[c].Project(points[f].origin);
      if (f == 2 && c > 0) pixel.x() += 1.5 * radius;
      takes[c].frames[f].push_back(Blob(pixel.x(), pixel.y()));
    }
  }
  const Eigen::Vector2d marker0 = takes[0].frames[0][0].pixel;
  takes[0].frames[0].push_back(Blob(marker0.x() + 50.0, marker0.y()));
  const Eigen::Vector2d marker1 = takes[0].frames[1][0].pixel;
  takes[0].frames[1].push_back(Blob(marker1.x() + 1.5 * radius, marker1.y()));
  const std::vector<const CameraCentroids*> pointers = {&takes[0], &takes[1], &takes[2]};
  const std::vector<WandObservation> found =
      ReidentifyPoints(cameras, {true, true, true}, pointers, std::vector<ReflectionMask>(3),
                       points, {0, 1, 2}, radius);
  std::vector<std::vector<int>> seen(3);  // seen[point]: the cameras
  for (const WandObservation& o : found) {
    EXPECT_EQ(o.marker, 0);
    EXPECT_LT((o.pixel - *cameras[o.camera].Project(points[o.wand].origin)).norm(), 1e-9);
    seen[o.wand].push_back(o.camera);
  }
  EXPECT_EQ(seen[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(seen[1], (std::vector<int>{1, 2}));
  EXPECT_TRUE(seen[2].empty());
  // An inactive camera contributes nothing.
  for (const WandObservation& o :
       ReidentifyPoints(cameras, {true, false, true}, pointers, std::vector<ReflectionMask>(3),
                        points, {0, 1, 2}, radius))
    EXPECT_NE(o.camera, 1);
}

}  // namespace
}  // namespace hamilton
