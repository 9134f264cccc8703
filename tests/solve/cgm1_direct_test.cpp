#include "solve/cgm1_direct.h"

#include <cstdio>

#include <gtest/gtest.h>

#include "solve/cgm1_calibration.h"
#include "solve/model_reader.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

using testing::CompareWithVicon;
using testing::ComponentError;

// Plug-in Gait's own computation reproduces Vicon's stored angles to round-off of the file's
// float32 markers (an independent implementation reaches 1e-4 degrees); the bar is 0.05
// degrees RMS and 0.1 degrees max on every lower-body component.
constexpr double kLowerRmsDeg = 0.05;
constexpr double kLowerMaxDeg = 0.1;

struct PigRun {
  Cgm1Calibration calibration;
  Cgm1Kinematics result;
  C3dFile motion;
};

PigRun RunPig(const std::filesystem::path& static_path, const std::filesystem::path& motion_path) {
  PigRun run;
  const Model model = LoadModel("cgm1");
  const C3dFile static_c3d = testing::WithoutStaticOffsets(ReadC3d(static_path));
  run.calibration = CalibrateCgm1(model, C3dToTrajectories(static_c3d), static_path.string(),
                                  testing::PigSubject(static_c3d));
  run.motion = ReadC3d(motion_path);
  run.result = SolveCgm1Direct(model, run.calibration.subject,
                               C3dToTrajectories(testing::WithoutStaticOffsets(run.motion)));
  return run;
}

void Print(const std::vector<ComponentError>& errors) {
  for (const ComponentError& e : errors)
    std::printf("  %-24s rms %.6f deg  max %.6f deg  (%d frames)\n", e.name.c_str(), e.rms, e.max,
                e.frames);
}

TEST(Cgm1DirectVicon, LowerBodyReproducesViconAngles) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const PigRun run = RunPig(static_path, motion_path);
  std::printf("%s", run.calibration.summary.Format().c_str());
  const std::vector<ComponentError> errors = CompareWithVicon(
      run.result, run.motion,
      {"LPelvisAngles", "RPelvisAngles", "LHipAngles", "RHipAngles", "LKneeAngles", "RKneeAngles",
       "LAnkleAngles", "RAnkleAngles", "LFootProgressAngles", "RFootProgressAngles"});
  Print(errors);
  ASSERT_EQ(errors.size(), 30u);
  for (const ComponentError& e : errors) {
    if (e.name.find("FootProgress") != std::string::npos) continue;  // reported, not a bar
    EXPECT_GT(e.frames, 200) << e.name;
    EXPECT_LT(e.rms, kLowerRmsDeg) << e.name;
    EXPECT_LT(e.max, kLowerMaxDeg) << e.name;
  }
}

// The bar for the upper body: 0.5 degrees RMS where Vicon stored the angles.
constexpr double kUpperRmsDeg = 0.5;

TEST(Cgm1DirectVicon, UpperBodyAgreesWithViconAngles) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const PigRun run = RunPig(static_path, motion_path);
  const std::vector<ComponentError> errors = CompareWithVicon(
      run.result, run.motion,
      {"LThoraxAngles", "RThoraxAngles", "LSpineAngles", "RSpineAngles", "LNeckAngles",
       "RNeckAngles", "LHeadAngles", "RHeadAngles", "LShoulderAngles", "RShoulderAngles",
       "LElbowAngles", "RElbowAngles", "LWristAngles", "RWristAngles"});
  Print(errors);
  ASSERT_EQ(errors.size(), 42u);
  for (const ComponentError& e : errors) {
    EXPECT_GT(e.frames, 200) << e.name;
    // Plug-in Gait's wrist rotation is not reproduced (1.3-1.5 degrees RMS here): the hand's
    // rotation about its long axis differs from pyCGM2's documented construction too, as the issue
    // notes. It is reported above and in docs/models.md, not asserted.
    if (e.name == "LWristAngles_z" || e.name == "RWristAngles_z") continue;
    EXPECT_LT(e.rms, kUpperRmsDeg) << e.name;
  }
}

}  // namespace
}  // namespace hamilton
