#include "reconstruct/camera_resection.h"

#include <random>

#include <gtest/gtest.h>

#include "core/rotation/conversions.h"
#include "tests/reconstruct/reconstruct_testing.h"

namespace hamilton {
namespace {

// The standard deviations of the rotation (rad, norm over the three axes) and the centre (m)
// that `noise_px` leaves on the pose solved from these points: sqrt(trace) of the blocks of
// sigma^2 (J^T J)^-1, with J the pixels' numeric Jacobian with respect to a left rotation vector
// and a centre shift.
Eigen::Vector2d PoseStdDev(const Camera& camera, const std::vector<Eigen::Vector3d>& points,
                           double noise_px) {
  Eigen::Matrix<double, 6, 6> information = Eigen::Matrix<double, 6, 6>::Zero();
  const double h = 1e-7;
  for (const Eigen::Vector3d& p : points) {
    Eigen::Matrix<double, 2, 6> jacobian;
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 6, 1> delta = Eigen::Matrix<double, 6, 1>::Zero();
      delta[k] = h;
      Camera moved = camera;
      const Eigen::Vector3d center = camera.CenterInWorld() + delta.tail<3>();
      moved.cam_from_world.rotation =
          QuaternionExp(delta.head<3>()) * camera.cam_from_world.rotation;
      moved.cam_from_world.translation = -(moved.cam_from_world.rotation * center);
      jacobian.col(k) = (*moved.Project(p) - *camera.Project(p)) / h;
    }
    information += jacobian.transpose() * jacobian;
  }
  const Eigen::Matrix<double, 6, 6> covariance = noise_px * noise_px * information.inverse();
  return {std::sqrt(covariance.topLeftCorner<3, 3>().trace()),
          std::sqrt(covariance.bottomRightCorner<3, 3>().trace())};
}

TEST(CameraResection, RecoversAKnockedPose) {
  const Camera truth = testing::RingRig(4).cameras[1];
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  testing::ObserveInVolume(truth, 2000, 0.2, 1, &points, &pixels);
  // Start from the pose 0.3 deg and 5 mm away.
  Camera start = truth;
  start.cam_from_world.rotation =
      QuaternionFromAxisAngle(Eigen::Vector3d(1, 0.3, -0.2), 0.3 * M_PI / 180.0) *
      truth.cam_from_world.rotation;
  start.cam_from_world.translation += Eigen::Vector3d(0.005, -0.002, 0.003);
  ResectionSummary summary;
  const Rigid3d pose = ResectCamera(start, points, pixels, {}, &summary);
  ASSERT_TRUE(summary.solved);
  EXPECT_EQ(summary.points, 2000);
  // Within 4 standard deviations of what the noise allows (the norm of three Gaussian errors
  // exceeds 4 sqrt(trace) with a probability far below 1e-3).
  const Eigen::Vector2d std_dev = PoseStdDev(truth, points, 0.2);
  const double rotation_error = AngularDistance(pose.rotation, truth.cam_from_world.rotation);
  const double center_error = (pose.InverseTranslation() - truth.CenterInWorld()).norm();
  EXPECT_LT(rotation_error, 4.0 * std_dev[0]);
  EXPECT_LT(center_error, 4.0 * std_dev[1]);
  std::printf("rotation error %.5f deg (sd %.5f), centre error %.3f mm (sd %.3f)\n",
              rotation_error * 180 / M_PI, std_dev[0] * 180 / M_PI, 1000 * center_error,
              1000 * std_dev[1]);
  // The residual RMS of 2D Gaussian noise of 0.2 px per axis: 0.2 sqrt(2) = 0.283 px.
  EXPECT_NEAR(summary.rms_px, 0.283, 0.02);
}

TEST(CameraResection, TooFewPointsKeepThePose) {
  const Camera camera = testing::RingRig(4).cameras[0];
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
  testing::ObserveInVolume(camera, 5, 0.2, 2, &points, &pixels);
  ResectionSummary summary;
  const Rigid3d pose = ResectCamera(camera, points, pixels, {}, &summary);
  EXPECT_FALSE(summary.solved);
  EXPECT_EQ(pose.translation, camera.cam_from_world.translation);
  EXPECT_THROW(ResectCamera(camera, points, {}), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
