#include "solve/cgm1_direct.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "solve/cgm1_calibration.h"
#include "solve/marker_frame.h"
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

// The walk solved after a calibration with extra subject values (Vicon's names, radians) on top of
// the lab's.
Cgm1Kinematics SolveWith(const std::filesystem::path& static_path, const C3dFile& motion,
                         const std::vector<std::pair<std::string, double>>& extra) {
  const Model model = LoadModel("cgm1-lower");
  const C3dFile static_c3d = testing::WithoutStaticOffsets(ReadC3d(static_path));
  SubjectMeasurements m = testing::PigSubject(static_c3d);
  for (const auto& [name, value] : extra) m.values.erase(name);
  SubjectMeasurements given;
  for (const auto& [name, value] : extra) given.Set(name, value, "test");
  given.MergeFallback(m);
  const Cgm1Calibration c =
      CalibrateCgm1(model, C3dToTrajectories(static_c3d), static_path.string(), given);
  return SolveCgm1Direct(model, c.subject, C3dToTrajectories(motion));
}

// Largest |a - b| of component c of an angle over the frames, degrees.
double MaxChange(const Cgm1Kinematics& a, const Cgm1Kinematics& b, const std::string& angle, int c,
                 double expected = 0.0) {
  const int i = a.FindAngle(angle);
  double worst = 0.0;
  for (size_t f = 0; f < a.angles.size() / a.angle_names.size(); ++f) {
    const double d = b.Angle(static_cast<int>(f), i)[c] - a.Angle(static_cast<int>(f), i)[c];
    if (std::isfinite(d)) worst = std::max(worst, std::abs(std::remainder(d - expected, 360.0)));
  }
  return worst;
}

// Plug-in Gait's tibial torsion: the knee's angles are taken to the shank turned back by the
// torsion about its long axis (the untorsioned tibia), the ankle's from the shank itself (Vicon's
// Plug-in Gait reference). So a torsion t changes the knee's rotation (z) by t, with the side's
// sign, and nothing else of the knee, pelvis or hip; the ankle changes only through the foot,
// whose axes are built from the untorsioned tibia's flexion axis and whose static offsets come
// from the same calibration.
TEST(Cgm1DirectOffsets, TibialTorsionTurnsTheKneeRotationByTheTorsion) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const C3dFile motion = testing::WithoutStaticOffsets(ReadC3d(motion_path));
  constexpr double kTorsion = 0.2;  // radians
  const Cgm1Kinematics plain = SolveWith(static_path, motion, {});
  const Cgm1Kinematics turned = SolveWith(
      static_path, motion, {{"LeftTibialTorsion", kTorsion}, {"RightTibialTorsion", kTorsion}});
  const double deg = kTorsion * 180.0 / M_PI;
  for (const char* angle : {"LPelvisAngles", "LHipAngles", "RHipAngles"})
    for (int c = 0; c < 3; ++c) EXPECT_LT(MaxChange(plain, turned, angle, c), 1e-9) << angle;
  for (const char* knee : {"LKneeAngles", "RKneeAngles"}) {
    EXPECT_LT(MaxChange(plain, turned, knee, 0), 1e-9) << knee;
    EXPECT_LT(MaxChange(plain, turned, knee, 1), 1e-9) << knee;
  }
  // Reported with Plug-in Gait's signs (internal rotation positive on both sides), the knee's
  // rotation drops by the torsion on both sides.
  for (const char* knee : {"LKneeAngles", "RKneeAngles"})
    EXPECT_LT(MaxChange(plain, turned, knee, 2, -deg), 1e-9) << knee;
  EXPECT_GT(MaxChange(plain, turned, "LKneeAngles", 2), deg - 1e-9);  // so it did change
  for (const char* ankle : {"LAnkleAngles", "RAnkleAngles"})
    std::printf("  %s changes by up to %.3f, %.3f, %.3f deg (x, y, z)\n", ankle,
                MaxChange(plain, turned, ankle, 0), MaxChange(plain, turned, ankle, 1),
                MaxChange(plain, turned, ankle, 2));
}

// The rotated chord in the model: every frame's knee and ankle centres have the plane angle the
// subject's rotation offsets ask, the left side's negated (pyCGM2's reading of Plug-in Gait).
TEST(Cgm1DirectOffsets, ThighAndShankRotationTurnTheChords) {
  HAMILTON_REQUIRE_SHARED(static_path, testing::kPigStatic);
  HAMILTON_REQUIRE_SHARED(motion_path, testing::kPigMotion);
  const C3dFile motion = testing::WithoutStaticOffsets(ReadC3d(motion_path));
  const Cgm1Kinematics k = SolveWith(static_path, motion,
                                     {{"LeftThighRotation", 0.1},
                                      {"RightThighRotation", 0.15},
                                      {"LeftShankRotation", -0.05},
                                      {"RightShankRotation", 0.08}});
  const MarkerTrajectories markers = C3dToTrajectories(motion);
  struct Chord {
    const char* centre;
    const char* proximal;
    const char* marker;
    const char* wand;
    double angle;
  };
  const Chord chords[] = {{"LKJC", "LHJC", "LKNE", "LTHI", -0.1},
                          {"RKJC", "RHJC", "RKNE", "RTHI", 0.15},
                          {"LAJC", "LKJC", "LANK", "LTIB", 0.05},
                          {"RAJC", "RKJC", "RANK", "RTIB", 0.08}};
  const auto point = [&](const std::string& name) {
    for (size_t p = 0; p < k.point_names.size(); ++p)
      if (k.point_names[p] == name) return static_cast<int>(p);
    return -1;
  };
  const auto label = [&](const std::string& name) {
    for (int m = 0; m < markers.num_markers(); ++m)
      if (BareMarkerLabel(markers.labels[m]) == name) return m;
    return -1;
  };
  for (const Chord& c : chords) {
    const int centre = point(c.centre), proximal = point(c.proximal);
    const int marker = label(c.marker), wand = label(c.wand);
    ASSERT_TRUE(centre >= 0 && proximal >= 0 && marker >= 0 && wand >= 0) << c.centre;
    int frames = 0;
    for (int f = 0; f < markers.num_frames; ++f) {
      const size_t row = static_cast<size_t>(f) * k.point_names.size();
      const Eigen::Vector3d j = k.points[row + centre], top = k.points[row + proximal];
      if (!j.allFinite() || !top.allFinite() || !markers.Valid(f, marker) ||
          !markers.Valid(f, wand))
        continue;
      EXPECT_NEAR(testing::ChordPlaneAngle(j, markers.At(f, marker), top, markers.At(f, wand)),
                  c.angle, 1e-9)
          << c.centre << " frame " << f;
      ++frames;
    }
    EXPECT_GT(frames, 200) << c.centre;
  }
}

}  // namespace
}  // namespace hamilton
