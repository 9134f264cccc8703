// The re-solve of a camera's pose and intrinsics from 2D-3D pairs (a knocked lens): the errors
// against what the injected noise allows, computed here independently of the solver from the
// numeric Jacobian of the projection.
#include "reconstruct/intrinsics_resection.h"

#include <random>

#include <gtest/gtest.h>

#include "core/rotation/conversions.h"
#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Standard deviations that `noise_px` leaves on the first `count` of fx, fy, cx, cy (pixels; the
// rest 0) and on the rotation (rad, sqrt of the trace of its block, last) when the rotation and
// those are solved with the centre fixed: sigma^2 (J^T J)^-1, J the numeric Jacobian of the
// pixels.
Eigen::Matrix<double, 5, 1> StdDev(const Camera& camera, const std::vector<Eigen::Vector3d>& points,
                                   double noise_px, int count) {
  const int n = 3 + count;
  Eigen::MatrixXd information = Eigen::MatrixXd::Zero(n, n);
  const double h = 1e-6;
  for (const Eigen::Vector3d& p : points) {
    Eigen::MatrixXd jacobian(2, n);
    for (int k = 0; k < n; ++k) {
      Camera moved = camera;
      if (k < 3) {
        Eigen::Vector3d delta = Eigen::Vector3d::Zero();
        delta[k] = h;
        moved.cam_from_world.rotation = QuaternionExp(delta) * camera.cam_from_world.rotation;
        moved.cam_from_world.translation =
            -(moved.cam_from_world.rotation * camera.CenterInWorld());
      } else {
        moved.intrinsics[kFx + k - 3] += h;
      }
      jacobian.col(k) = (*moved.Project(p) - *camera.Project(p)) / h;
    }
    information += jacobian.transpose() * jacobian;
  }
  const Eigen::MatrixXd covariance = noise_px * noise_px * information.inverse();
  Eigen::Matrix<double, 5, 1> out = Eigen::Matrix<double, 5, 1>::Zero();
  for (int i = 0; i < count; ++i) out[i] = std::sqrt(covariance(3 + i, 3 + i));
  out[4] = std::sqrt(covariance.topLeftCorner<3, 3>().trace());
  return out;
}

// The camera knocked: turned by `degrees` about a tilted axis through its centre, its focal
// length changed by `focal_percent`.
Camera Knocked(const Camera& camera, double degrees, double focal_percent) {
  Camera out = camera;
  out.cam_from_world.rotation =
      QuaternionFromAxisAngle(Eigen::Vector3d(1, 0.4, -0.2), degrees * kDeg) *
      camera.cam_from_world.rotation;
  out.cam_from_world.translation = -(out.cam_from_world.rotation * camera.CenterInWorld());
  out.intrinsics[kFx] *= 1.0 + focal_percent / 100.0;
  out.intrinsics[kFy] *= 1.0 + focal_percent / 100.0;
  return out;
}

struct Errors {
  Eigen::Vector4d intrinsics;  // fx, fy, cx, cy: solved - true, pixels
  double rotation_rad = 0.0;
};

Errors ErrorsOf(const Camera& solved, const Camera& truth) {
  Errors e;
  for (int i = 0; i < 4; ++i) e.intrinsics[i] = solved.intrinsics[i] - truth.intrinsics[i];
  e.rotation_rad = AngularDistance(solved.cam_from_world.rotation, truth.cam_from_world.rotation);
  return e;
}

// The camera before the knock turned by the pose-only re-solve with its centre held (as the
// bumped-camera check starts the intrinsics' re-solve: a pose-only fit with the centre free
// would mimic the focal change by a move along the axis).
Camera TurnedStart(const Camera& before, const std::vector<Eigen::Vector3d>& points,
                   const std::vector<Eigen::Vector2d>& pixels) {
  ResectionOptions centre_held;
  centre_held.translation_chi2 = -1.0;
  Camera start = before;
  start.cam_from_world = ResectCamera(before, points, pixels, centre_held);
  return start;
}

// Pairs of `truth` in the volume and the start of their re-solve from the camera `before`.
struct Scene {
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  Camera start;
};

Scene Observed(const Camera& before, const Camera& truth, int n, double noise_px, uint32_t seed) {
  Scene scene;
  testing::ObserveInVolume(truth, n, noise_px, seed, &scene.points, &scene.pixels);
  scene.start = TurnedStart(before, scene.points, scene.pixels);
  return scene;
}

// A 0.5 % focal change with a 0.3 deg knock, started from the camera before it (the rotation
// re-solved first, as the bumped-camera check does): every parameter within 4 standard
// deviations of the truth, and the solver's own standard errors agree with the independent ones.
TEST(IntrinsicsResection, RecoversAKnockedLens) {
  const Camera before = testing::RingRig(4).cameras[1];
  const Camera truth = Knocked(before, 0.3, 0.5);
  const double noise_px = 0.2;
  const Scene scene = Observed(before, truth, 3000, noise_px, 3);
  const auto& [points, pixels, start] = scene;
  IntrinsicsResectionSummary summary;
  const Camera solved = ResectCameraAndIntrinsics(start, points, pixels, {}, {}, &summary);
  ASSERT_TRUE(summary.pose.solved);
  EXPECT_FALSE(summary.pose.center_moved);
  EXPECT_FALSE(summary.principal_point_freed);  // neither the principal point
  EXPECT_FALSE(summary.distortion_freed);       // nor the distortion changed
  const Eigen::Matrix<double, 5, 1> sd = StdDev(truth, points, noise_px, 2);
  const Errors e = ErrorsOf(solved, truth);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(e.intrinsics[i]), 4.0 * sd[i]) << "parameter " << i;
    EXPECT_NEAR(summary.standard_error[i], sd[i], 0.2 * sd[i]) << "parameter " << i;
  }
  EXPECT_EQ(e.intrinsics[2], 0.0);  // kept
  EXPECT_EQ(summary.standard_error[2], 0.0);
  EXPECT_LT(e.rotation_rad, 4.0 * sd[4]);
  EXPECT_NEAR(summary.pose.rms_px, noise_px * std::sqrt(2.0), 0.1 * noise_px);
  std::printf(
      "fx error %.3f px (sd %.3f), cx error %.3f px (sd %.3f), rotation %.5f deg (sd %.5f)\n",
      e.intrinsics[0], sd[0], e.intrinsics[2], sd[2], e.rotation_rad / kDeg, sd[4] / kDeg);
}

// A pure turn: the intrinsics stay within their noise of the ones before it.
TEST(IntrinsicsResection, APureTurnLeavesTheIntrinsics) {
  const Camera before = testing::RingRig(4).cameras[2];
  const Camera truth = Knocked(before, 0.2, 0.0);
  const Scene scene = Observed(before, truth, 2000, 0.2, 4);
  const auto& [points, pixels, start] = scene;
  IntrinsicsResectionSummary summary;
  const Camera solved = ResectCameraAndIntrinsics(start, points, pixels, {}, {}, &summary);
  ASSERT_TRUE(summary.pose.solved);
  const Eigen::Matrix<double, 5, 1> sd = StdDev(truth, points, 0.2, 2);
  const Errors e = ErrorsOf(solved, truth);
  for (int i = 0; i < 2; ++i) EXPECT_LT(std::abs(e.intrinsics[i]), 4.0 * sd[i]) << i;
  EXPECT_LT(e.rotation_rad, 4.0 * sd[4]);
  EXPECT_FALSE(summary.principal_point_freed);
  EXPECT_FALSE(summary.distortion_freed);
  for (int i = kK1; i < kNumIntrinsics; ++i) EXPECT_EQ(solved.intrinsics[i], before.intrinsics[i]);
}

// A lens whose distortion changed too (k1 by 0.03: ~2 px at the image corners) frees k1 and k2
// by the chi-square test; a test that never frees them leaves a larger residual.
TEST(IntrinsicsResection, FreesTheDistortionWhenTheDataDetermineIt) {
  const Camera before = testing::RingRig(4).cameras[0];
  Camera truth = Knocked(before, 0.2, 0.5);
  truth.intrinsics[kK1] += 0.03;
  const Scene scene = Observed(before, truth, 3000, 0.2, 5);
  const auto& [points, pixels, start] = scene;
  IntrinsicsResectionSummary freed;
  const Camera solved = ResectCameraAndIntrinsics(start, points, pixels, {}, {}, &freed);
  ASSERT_TRUE(freed.pose.solved);
  EXPECT_TRUE(freed.distortion_freed);
  EXPECT_GT(freed.distortion_gain, 13.8);
  EXPECT_GT(freed.standard_error[4], 0.0);
  EXPECT_LT(std::abs(solved.intrinsics[kK1] - truth.intrinsics[kK1]),
            4.0 * freed.standard_error[4]);
  IntrinsicsResectionOptions never;
  never.distortion_chi2 = -1.0;
  IntrinsicsResectionSummary kept;
  ResectCameraAndIntrinsics(start, points, pixels, {}, never, &kept);
  EXPECT_FALSE(kept.distortion_freed);
  EXPECT_GT(kept.pose.rms_px, freed.pose.rms_px);
}

// A principal point shifted by 4 px with the focal change: freed by the chi-square test and
// recovered within 4 standard deviations (those of the fit with cx, cy free, much wider).
TEST(IntrinsicsResection, FreesThePrincipalPointWhenTheDataDetermineIt) {
  const Camera before = testing::RingRig(4).cameras[3];
  Camera truth = Knocked(before, 0.2, 0.5);
  truth.intrinsics[kCx] += 4.0;
  truth.intrinsics[kCy] -= 3.0;
  const Scene scene = Observed(before, truth, 3000, 0.2, 7);
  const auto& [points, pixels, start] = scene;
  IntrinsicsResectionSummary summary;
  const Camera solved = ResectCameraAndIntrinsics(start, points, pixels, {}, {}, &summary);
  ASSERT_TRUE(summary.pose.solved);
  EXPECT_TRUE(summary.principal_point_freed);
  EXPECT_GT(summary.principal_point_gain, 13.8);
  const Eigen::Matrix<double, 5, 1> sd = StdDev(truth, points, 0.2, 4);
  const Errors e = ErrorsOf(solved, truth);
  for (int i = 0; i < 4; ++i) {
    EXPECT_LT(std::abs(e.intrinsics[i]), 4.0 * sd[i]) << "parameter " << i;
    EXPECT_NEAR(summary.standard_error[i], sd[i], 0.2 * sd[i]) << "parameter " << i;
  }
  EXPECT_LT(e.rotation_rad, 4.0 * sd[4]);
}

TEST(IntrinsicsResection, TooFewPointsOrBadOptions) {
  const Camera camera = testing::RingRig(4).cameras[0];
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  testing::ObserveInVolume(camera, 5, 0.2, 6, &points, &pixels);
  IntrinsicsResectionSummary summary;
  const Camera out = ResectCameraAndIntrinsics(camera, points, pixels, {}, {}, &summary);
  EXPECT_FALSE(summary.pose.solved);
  EXPECT_EQ(out.intrinsics, camera.intrinsics);
  IntrinsicsResectionOptions bad;
  bad.distortion_chi2 = std::nan("");
  EXPECT_NE(bad.Check(), "");
  IntrinsicsResectionOptions bad_point;
  bad_point.principal_point_chi2 = std::nan("");
  EXPECT_NE(bad_point.Check(), "");
  EXPECT_THROW(ResectCameraAndIntrinsics(camera, points, pixels, {}, bad), std::invalid_argument);
  pixels.pop_back();
  EXPECT_THROW(ResectCameraAndIntrinsics(camera, points, pixels), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
