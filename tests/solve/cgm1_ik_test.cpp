#include "solve/cgm1_ik.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "solve/model_reader.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

// The issue's bars for a rigid-segment IK against Vicon's per-frame Plug-in Gait on the same walk
// (testing::ExpectWithinIkBars, and the marker residual here): the difference is soft tissue,
// which per-frame frames follow and a rigid skeleton cannot.
constexpr double kResidualMm = 5.0;

TEST(Cgm1IkVicon, RigidSkeletonFitsTheWalkWithinTheIssueBars) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const Model model = LoadModel("cgm1-lower");
  const C3dFile static_c3d = testing::WithoutStaticOffsets(ReadC3d(static_path));
  const Cgm1Calibration calibration = CalibrateCgm1(
      model, C3dToTrajectories(static_c3d), static_path.string(), testing::PigSubject(static_c3d));
  const C3dFile motion = ReadC3d(motion_path);
  const Cgm1IkResult ik =
      SolveCgm1Ik(model, calibration.subject, calibration.rigid, C3dToTrajectories(motion));
  std::printf("marker residual %.3f mm RMS, %.2f iterations a frame\n", ik.ik.marker_rmse_mm,
              ik.ik.mean_iterations);
  const std::vector<testing::ComponentError> errors =
      testing::CompareWithVicon(ik.kinematics, motion, testing::kIkBarAngles);
  ASSERT_EQ(errors.size(), 24u);
  testing::ExpectWithinIkBars(errors);
  EXPECT_LT(ik.ik.marker_rmse_mm, kResidualMm);
}

}  // namespace
}  // namespace hamilton
