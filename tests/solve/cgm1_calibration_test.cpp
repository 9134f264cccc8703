#include "solve/cgm1_calibration.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "solve/calibrate_subject.h"
#include "solve/model_reader.h"
#include "tests/solve/pig_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

const UsedMeasurement* Used(const Cgm1CalibrationSummary& s, const std::string& name) {
  for (const UsedMeasurement& m : s.used)
    if (m.name == name) return &m;
  return nullptr;
}

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Cgm1Calibration, StaticOffsetsMatchTheOnesViconComputed) {
  HAMILTON_REQUIRE_SHARED(path, testing::kPigStatic);
  const C3dFile original = ReadC3d(path);
  const C3dFile zeroed = testing::WithoutStaticOffsets(original);
  const Cgm1Calibration c = CalibrateCgm1(LoadModel("cgm1"), C3dToTrajectories(zeroed),
                                          path.string(), testing::PigSubject(zeroed));
  // Computed from our copy, whose stored offsets are zero; compared with the original's.
  const SubjectMeasurements vicon = SubjectFromC3dProcessing(original, "original");
  for (const char* name : {"LeftStaticPlantFlex", "RightStaticPlantFlex", "LeftStaticRotOff",
                           "RightStaticRotOff", "LeftAnkleAbAdd", "RightAnkleAbAdd"}) {
    double ours = NAN;
    for (const UsedMeasurement& m : c.summary.computed)
      if (m.name == name) ours = m.value;
    // Vicon stores float32 radians; 1e-5 rad is 0.0006 degrees.
    EXPECT_NEAR(ours, *vicon.Get(name), 1e-5) << name;
  }
  EXPECT_EQ(c.summary.frames_used, 94);
  // The six offsets, HeadOffset, PelvisLength: Vicon's PROCESSING holds what it computed.
  EXPECT_EQ(c.summary.ignored_inputs.size(), 8u);
}

TEST(Cgm1Calibration, SubjectFileWinsOverProcessingAndSourcesAreReported) {
  HAMILTON_REQUIRE_SHARED(path, testing::kPigStatic);
  const fs::path subject = testing::TempDir() / "subject.toml";
  std::ofstream(subject) << "[subject]\nMarkerDiameter = 16\nLeftLegLength = 810.0\n";
  const SubjectMeasurements m = GatherMeasurements(path, subject);
  const Cgm1Calibration c =
      CalibrateCgm1(LoadModel("cgm1-lower"), ReadC3dTrajectories(path), path.string(), m);
  EXPECT_EQ(Used(c.summary, "LeftLegLength")->value, 810.0);
  EXPECT_EQ(Used(c.summary, "LeftLegLength")->source, subject.string());
  EXPECT_EQ(Used(c.summary, "RightLegLength")->value, 800.0);
  EXPECT_EQ(Used(c.summary, "RightLegLength")->source, "PROCESSING of " + path.string());
  EXPECT_NEAR(c.subject.left.leg_length_m, 0.81, 1e-12);
  EXPECT_NEAR(c.subject.marker_diameter_m, 0.016, 1e-12);
}

TEST(Cgm1Calibration, MissingValuesComeFromTheRegressionsAndTheStaticTrial) {
  HAMILTON_REQUIRE_SHARED(path, testing::kPigStatic);
  SubjectMeasurements m;
  for (const char* side : {"Left", "Right"}) {
    m.Set(std::string(side) + "KneeWidth", 105.0, "test");
    m.Set(std::string(side) + "AnkleWidth", 55.0, "test");
  }
  const Cgm1Calibration c =
      CalibrateCgm1(LoadModel("cgm1-lower"), ReadC3dTrajectories(path), path.string(), m);
  EXPECT_EQ(Used(c.summary, "InterAsisDistance")->source.rfind("estimated", 0), 0u);
  EXPECT_EQ(Used(c.summary, "LeftLegLength")->source.rfind("estimated", 0), 0u);
  EXPECT_EQ(Used(c.summary, "LeftAsisTrocanterDistance")->source.rfind("estimated", 0), 0u);
  EXPECT_EQ(Used(c.summary, "MarkerDiameter")->value, 14.0);  // Vicon's default
  // Vicon measured 199.9 mm between the ASIS markers of this trial.
  EXPECT_NEAR(c.subject.inter_asis_m, 0.1999, 0.002);
}

TEST(Cgm1Calibration, BadInputNamesTheKeyOrTheMarkers) {
  HAMILTON_REQUIRE_SHARED(path, testing::kPigStatic);
  const Model model = LoadModel("cgm1-lower");
  MarkerTrajectories trial = ReadC3dTrajectories(path);
  const SubjectMeasurements good = testing::PigSubject(ReadC3d(path));
  SubjectMeasurements bad = good;
  bad.Set("MarkerDiameter", 500.0, "subject.toml");
  std::string e = ErrorOf([&] { CalibrateCgm1(model, trial, path.string(), bad); });
  EXPECT_NE(e.find("subject.toml: MarkerDiameter: value 500 mm is out of range"), std::string::npos)
      << e;
  bad = good;
  bad.values.erase("LeftKneeWidth");
  e = ErrorOf([&] { CalibrateCgm1(model, trial, path.string(), bad); });
  EXPECT_NE(e.find("LeftKneeWidth: missing"), std::string::npos) << e;
  for (std::string& label : trial.labels)
    if (label == "LTOE" || label == "RKNE") label += "_renamed";
  e = ErrorOf([&] { CalibrateCgm1(model, trial, path.string(), good); });
  EXPECT_NE(e.find(path.string()), std::string::npos) << e;
  EXPECT_NE(e.find("lacks markers the model needs: LTOE, RKNE"), std::string::npos) << e;
}

TEST(Cgm1Calibration, RotationOffsetsAreAcceptedAndCheckedAnkleAbAddIsComputed) {
  HAMILTON_REQUIRE_SHARED(path, testing::kPigStatic);
  const fs::path subject = testing::TempDir() / "subject.toml";
  std::ofstream(subject) << "[subject]\nMarkerDiameter = 16\nLeftThighRotation = 0.1\n"
                            "RightShankRotation = -0.05\n";
  const Model model = LoadModel("cgm1-lower");
  const MarkerTrajectories trial = ReadC3dTrajectories(path);
  const Cgm1Calibration c =
      CalibrateCgm1(model, trial, path.string(), GatherMeasurements(path, subject));
  EXPECT_EQ(Used(c.summary, "LeftThighRotation")->value, 0.1);
  EXPECT_EQ(Used(c.summary, "LeftThighRotation")->source, subject.string());
  EXPECT_EQ(Used(c.summary, "LeftThighRotation")->unit, "rad");
  EXPECT_EQ(c.subject.right.shank_rotation_rad, -0.05);
  EXPECT_EQ(c.subject.left.shank_rotation_rad, 0.0);  // the C3D's PROCESSING value, 0
  SubjectMeasurements bad = testing::PigSubject(ReadC3d(path));
  bad.Set("LeftThighRotation", 1.5, "subject.toml");
  std::string e = ErrorOf([&] { CalibrateCgm1(model, trial, path.string(), bad); });
  EXPECT_NE(e.find("subject.toml: LeftThighRotation: value 1.5 rad is out of range"),
            std::string::npos)
      << e;
  // The ankle's ab/adduction offset is computed from the static trial (Plug-in Gait does), so a
  // given one is ignored and listed. With the chord's ankle centre it is 0 by construction (the
  // chord puts ANK - AJC at a right angle to the shank's axis), as Vicon stored in this file.
  SubjectMeasurements given = testing::PigSubject(ReadC3d(path));
  given.Set("RightAnkleAbAdd", 0.1, "subject.toml");
  const Cgm1Calibration computed = CalibrateCgm1(model, trial, path.string(), given);
  const auto& ignored = computed.summary.ignored_inputs;
  EXPECT_NE(std::find(ignored.begin(), ignored.end(), "RightAnkleAbAdd"), ignored.end());
  for (bool left : {true, false}) {
    const double abadd = computed.subject.side(left).ankle_abadd_rad;
    std::printf("%s AnkleAbAdd %.3g rad (Vicon's PROCESSING: 0)\n", left ? "Left" : "Right", abadd);
    EXPECT_LT(std::abs(abadd), 1e-9);
  }
}

TEST(Cgm1Calibration, SubjectPrefixedLabelsAreAccepted) {
  HAMILTON_REQUIRE_SHARED(path, testing::kPigStatic);
  MarkerTrajectories trial = ReadC3dTrajectories(path);
  for (std::string& label : trial.labels) label = "Subject:" + label;
  const SubjectMeasurements m = testing::PigSubject(ReadC3d(path));
  EXPECT_NO_THROW(CalibrateCgm1(LoadModel("cgm1-lower"), trial, path.string(), m));
}

}  // namespace
}  // namespace hamilton
