// Harrington's regression on a pelvis whose width and depth give round numbers: PW = 200 mm,
// PD = 150 mm, level, facing +Y, right towards +X.
#include "solve/harrington_hip.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "tests/testing.h"

namespace hamilton {
namespace {

TEST(HarringtonHip, TheRegressionInThePelvisFrame) {
  const PelvisMarkers p{{-0.1, 0.0, 1.0}, {0.1, 0.0, 1.0}, {-0.05, -0.15, 1.0}, {0.05, -0.15, 1.0}};
  // lateral 0.33 * 200 + 7.3 = 73.3, anterior -0.24 * 150 - 9.9 = -45.9,
  // superior -0.30 * 200 - 10.9 = -70.9 (mm)
  EXPECT_MATRIX_NEAR(HarringtonHipCentre(p, false), Eigen::Vector3d(0.0733, -0.0459, 1.0 - 0.0709),
                     1e-12);
  EXPECT_MATRIX_NEAR(HarringtonHipCentre(p, true), Eigen::Vector3d(-0.0733, -0.0459, 1.0 - 0.0709),
                     1e-12);
}

TEST(HarringtonHip, FollowsThePelvisWhenItTurns) {
  const PelvisMarkers p{
      {-0.1, 0.0, 1.0}, {0.1, 0.0, 1.0}, {-0.05, -0.15, 1.05}, {0.05, -0.15, 1.05}};
  const Eigen::Matrix3d r =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -0.4, 1.0).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(0.3, -2.0, 0.1);
  const PelvisMarkers moved{r * p.lasi + t, r * p.rasi + t, r * p.lpsi + t, r * p.rpsi + t};
  for (bool left : {true, false})
    EXPECT_MATRIX_NEAR(HarringtonHipCentre(moved, left), r * HarringtonHipCentre(p, left) + t,
                       1e-12);
}

}  // namespace
}  // namespace hamilton
