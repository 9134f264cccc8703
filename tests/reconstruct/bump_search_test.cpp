// The wide search of a knocked camera (reconstruct/bump_search.h): a camera turned by 1.5 deg
// (about 30 px, far beyond the 8 px leave-one-out search) among markers and stray blobs: the
// displacement vote finds the image shift, and the re-solve from it the turned pose.
#include "reconstruct/bump_search.h"

#include <random>

#include <gtest/gtest.h>

#include "core/rotation/conversions.h"

namespace hamilton {
namespace {

Camera TestCamera() {
  Eigen::Matrix3d K;
  K << 1200.0, 0.0, 641.0, 0.0, 1200.0, 509.0, 0.0, 0.0, 1.0;
  // At (4, 0, 2.5) m looking at (0, 0, 1) m.
  const Eigen::Vector3d center(4.0, 0.0, 2.5);
  const Eigen::Vector3d z = (Eigen::Vector3d(0.0, 0.0, 1.0) - center).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  Eigen::Matrix3d R;
  R.row(0) = x;
  R.row(1) = z.cross(x);
  R.row(2) = z;
  const Eigen::Quaterniond q(R);
  return MakeCamera("cam", 1280, 1024, K, {-0.08, 0.01, 0.0, 0.0}, Rigid3d(q, -(q * center)));
}

struct Scene {
  Camera before, after;
  std::vector<std::vector<Centroid>> centroids;  // what the turned camera sees, per frame
  std::vector<SearchFrame> frames;
};

// 60 frames of 40 markers in the volume, 0.2 px noise, 3 stray blobs a frame.
Scene KnockedScene(double degrees) {
  Scene scene;
  scene.before = TestCamera();
  scene.after = scene.before;
  const Eigen::Quaterniond turn(
      Eigen::AngleAxisd(degrees * M_PI / 180.0, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d center = scene.before.CenterInWorld();
  scene.after.cam_from_world.rotation = turn * scene.before.cam_from_world.rotation;
  scene.after.cam_from_world.translation = -(scene.after.cam_from_world.rotation * center);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.2);
  scene.centroids.resize(60);
  for (int f = 0; f < 60; ++f) {
    SearchFrame& frame = scene.frames.emplace_back();
    for (int m = 0; m < 40; ++m) {
      const Eigen::Vector3d point(u(rng), u(rng), 1.0 + 0.8 * u(rng));
      frame.points.push_back(point);
      const std::optional<Eigen::Vector2d> pixel = scene.after.Project(point);
      if (!pixel) continue;
      Centroid c;
      c.pixel = *pixel + Eigen::Vector2d(noise(rng), noise(rng));
      scene.centroids[f].push_back(c);
    }
    for (int s = 0; s < 3; ++s) {
      Centroid c;
      c.pixel = Eigen::Vector2d(640.0 + 600.0 * u(rng), 512.0 + 500.0 * u(rng));
      scene.centroids[f].push_back(c);
    }
  }
  for (int f = 0; f < 60; ++f) scene.frames[f].centroids = &scene.centroids[f];
  return scene;
}

TEST(BumpSearch, TheVoteFindsTheImageShift) {
  const Scene scene = KnockedScene(1.5);
  const std::optional<Eigen::Vector2d> shift =
      DominantImageShift(scene.before, scene.frames, WideSearchOptions());
  ASSERT_TRUE(shift.has_value());
  // The image moves by about f tan(1.5 deg) ~ 31 px (a nod about x).
  Camera turned = scene.before;
  turned.cam_from_world = TurnByImageShift(scene.before, *shift);
  const double turn_deg =
      AngularDistance(turned.cam_from_world.rotation, scene.after.cam_from_world.rotation) * 180.0 /
      M_PI;
  std::printf("shift (%.2f, %.2f) px, the turn from it %.4f deg off\n", shift->x(), shift->y(),
              turn_deg);
  EXPECT_NEAR(shift->norm(), 1200.0 * std::tan(1.5 * M_PI / 180.0), 3.0);
  // A start for the re-solve: within half its first match radius (6 px at f 1200: 0.14 deg).
  EXPECT_LT(turn_deg, 0.5 * WideSearchOptions().first_radius_px / 1200.0 * 180.0 / M_PI);
}

TEST(BumpSearch, TheResolveFromTheShiftFindsThePose) {
  const Scene scene = KnockedScene(1.5);
  WideSearchSummary summary;
  const Rigid3d pose = WideSearchResection(scene.before, scene.frames, WideSearchOptions(),
                                           ResectionOptions(), &summary);
  ASSERT_TRUE(summary.found);
  const double error_deg =
      AngularDistance(pose.rotation, scene.after.cam_from_world.rotation) * 180.0 / M_PI;
  std::printf("%d of %d centroids matched, pose %.5f deg off\n", summary.matched, summary.centroids,
              error_deg);
  // The bar for a repaired pose (0.01 deg; measured 0.0027 deg).
  EXPECT_LT(error_deg, 0.01);
  EXPECT_GT(summary.matched, 0.9 * (summary.centroids - 3 * 60));
}

// Only stray blobs (the markers' centroids gone): their displacements spread, no cell holds 20 %
// of the projections.
TEST(BumpSearch, NoPeakNoShift) {
  Scene scene = KnockedScene(1.5);
  for (std::vector<Centroid>& frame : scene.centroids) frame.erase(frame.begin(), frame.end() - 3);
  EXPECT_FALSE(DominantImageShift(scene.before, scene.frames, WideSearchOptions()).has_value());
  WideSearchSummary summary;
  const Rigid3d pose = WideSearchResection(scene.before, scene.frames, WideSearchOptions(),
                                           ResectionOptions(), &summary);
  EXPECT_FALSE(summary.found);
  EXPECT_LT(AngularDistance(pose.rotation, scene.before.cam_from_world.rotation), 1e-12);
  WideSearchOptions bad;
  bad.bin_px = 0.0;
  EXPECT_NE(bad.Check(), "");
}

}  // namespace
}  // namespace hamilton
