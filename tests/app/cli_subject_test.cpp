// `hamilton calibrate-subject` and `hamilton solve MOTION --skeleton ... --out DIR` as a user runs
// them on Vicon's Plug-in Gait files: the calibrated subject, angles.csv and solved.c3d, and the
// bad-input exits.
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "core/io/angles_csv.h"
#include "core/io/c3d.h"
#include "tests/app/cli_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::Hamilton;
using testing::Result;
using testing::WriteText;

constexpr const char* kStatic = "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d";
constexpr const char* kMotion = "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d";

// Vicon stores its angles as float32 degrees; Hamilton's agree to the bar (0.1 degrees
// max on the lower body; see tests/solve/cgm1_direct_test.cpp for the figures).
constexpr double kAgreementDeg = 0.1;

TEST(CliSubject, CalibrateThenSolveWritesAnglesAndSolvedC3d) {
  HAMILTON_REQUIRE_SHARED(static_trial, kStatic);
  HAMILTON_REQUIRE_SHARED(motion, kMotion);
  const fs::path dir = testing::TempDir();
  WriteText(dir / "subject.toml", "[subject]\nMarkerDiameter = 16\nFlatFoot = true\n");
  const fs::path skeleton = dir / "skeleton.toml";
  const Result cal =
      Hamilton("calibrate-subject " + static_trial.string() + " --model cgm1-lower --subject " +
               (dir / "subject.toml").string() + " --out " + skeleton.string());
  ASSERT_EQ(cal.status, 0) << cal.output;
  EXPECT_NE(cal.output.find("LeftStaticPlantFlex"), std::string::npos) << cal.output;
  EXPECT_NE(cal.output.find("marker residuals"), std::string::npos) << cal.output;
  EXPECT_NE(cal.output.find("MarkerDiameter"), std::string::npos) << cal.output;

  const fs::path out = dir / "out";
  const Result solve = Hamilton("solve " + motion.string() + " --skeleton " + skeleton.string() +
                                " --out " + out.string() + " --method direct");
  ASSERT_EQ(solve.status, 0) << solve.output;
  const AngleTable angles = ReadAnglesCsv(out / "angles.csv");
  EXPECT_EQ(angles.num_frames(), 315);
  EXPECT_NEAR(angles.rate_hz, 100.0, 1e-9);
  const C3dFile solved = ReadC3d(out / "solved.c3d");
  const std::vector<std::string> listed = solved.Find("POINT", "ANGLES")->Strings();
  EXPECT_EQ(listed.size(), angles.names.size());
  // The knee angles in angles.csv, in solved.c3d and in Vicon's file agree.
  const C3dFile vicon = ReadC3d(motion);
  auto column = [](const C3dFile& f, const std::string& label) {
    const std::vector<std::string> labels = f.PointLabels();
    return static_cast<int>(std::find(labels.begin(), labels.end(), label) - labels.begin());
  };
  const int a = static_cast<int>(
      std::find(angles.names.begin(), angles.names.end(), "LKneeAngles") - angles.names.begin());
  const int ours = column(solved, "LKneeAngles"), theirs = column(vicon, "LKneeAngles");
  ASSERT_LT(ours, solved.num_points);
  int compared = 0;
  for (int f = 0; f < vicon.num_frames; ++f) {
    const double csv = angles.values[f * angles.names.size() + a].x();
    if (!vicon.Point(f, theirs).Valid() || !std::isfinite(csv)) continue;
    EXPECT_NEAR(csv, vicon.Point(f, theirs).x, kAgreementDeg) << f;
    EXPECT_NEAR(solved.Point(f, ours).x, csv, 1e-3) << f;  // float32 in the C3D
    ++compared;
  }
  EXPECT_GT(compared, 200);
  EXPECT_LT(column(solved, "LKJC"), solved.num_points);  // joint centres as virtual points

  // IK mode with the same calibrated subject (its figures: tests/solve/cgm1_ik_test.cpp).
  const Result ik = Hamilton("solve " + motion.string() + " --skeleton " + skeleton.string() +
                             " --out " + (dir / "ik").string() + " --method ik");
  ASSERT_EQ(ik.status, 0) << ik.output;
  EXPECT_NE(ik.output.find("marker"), std::string::npos) << ik.output;
  EXPECT_EQ(ReadAnglesCsv(dir / "ik" / "angles.csv").num_frames(), 315);
}

TEST(CliSubject, BadInputExitsTwoNamingTheProblem) {
  HAMILTON_REQUIRE_SHARED(static_trial, kStatic);
  const fs::path dir = testing::TempDir();
  // A trial without the model's markers (every label renamed): named with the file.
  MarkerTrajectories renamed = ReadC3dTrajectories(static_trial);
  for (std::string& label : renamed.labels) label = "X" + label;
  WriteC3dTrajectories(dir / "static.c3d", renamed);
  const Result missing = Hamilton("calibrate-subject " + (dir / "static.c3d").string() +
                                  " --model cgm1-lower --out " + (dir / "s.toml").string());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("static.c3d"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find("LASI"), std::string::npos) << missing.output;
  EXPECT_FALSE(fs::exists(dir / "s.toml"));
  // An unknown model.
  const Result model = Hamilton("calibrate-subject " + static_trial.string() +
                                " --model cgm9 --out " + (dir / "s.toml").string());
  EXPECT_EQ(model.status, 2) << model.output;
  EXPECT_NE(model.output.find("cgm9"), std::string::npos) << model.output;
  // A subject value out of range names the key.
  WriteText(dir / "subject.toml", "[subject]\nMarkerDiameter = 160\n");
  const Result range =
      Hamilton("calibrate-subject " + static_trial.string() + " --subject " +
               (dir / "subject.toml").string() + " --out " + (dir / "s.toml").string());
  EXPECT_EQ(range.status, 2) << range.output;
  EXPECT_NE(range.output.find("MarkerDiameter"), std::string::npos) << range.output;
  // A motion trial whose labels match nothing of the model.
  ASSERT_EQ(Hamilton("calibrate-subject " + static_trial.string() + " --model cgm1-lower --out " +
                     (dir / "s.toml").string())
                .status,
            0);
  const Result labels = Hamilton("solve " + (dir / "static.c3d").string() + " --skeleton " +
                                 (dir / "s.toml").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(labels.status, 2) << labels.output;
  EXPECT_NE(labels.output.find("no trajectory label matches"), std::string::npos) << labels.output;
  EXPECT_FALSE(fs::exists(dir / "o" / "angles.csv"));
}

// A synthetic session has no skeleton.toml: `hamilton run` calibrates the subject from its static
// take (model humanoid), then reconstructs and solves; `calibrate-subject DIR` does that step
// alone.
TEST(CliSubject, RunCalibratesTheSubjectOfASyntheticSession) {
  const fs::path dir = testing::TempDir() / "session";
  ASSERT_EQ(Hamilton("synth --preset tiny --seed 5 --out " + dir.string()).status, 0);
  ASSERT_FALSE(fs::exists(dir / "skeleton.toml"));
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");  // no calibration: faster
  const Result run = Hamilton("run " + dir.string() + " --keep-rig --no-report");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("45 of 45 model markers labelled"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("subject      model humanoid"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("45 markers (labelled)"), std::string::npos) << run.output;
  EXPECT_TRUE(fs::exists(dir / "skeleton.toml"));
  EXPECT_TRUE(fs::exists(dir / "results" / "joints.csv"));

  fs::remove(dir / "skeleton.toml");
  const Result alone = Hamilton("calibrate-subject " + dir.string());
  EXPECT_EQ(alone.status, 0) << alone.output;
  EXPECT_NE(alone.output.find("marker residuals"), std::string::npos) << alone.output;
  EXPECT_TRUE(fs::exists(dir / "skeleton.toml"));
  const Result out = Hamilton("calibrate-subject " + dir.string() + " --out x.toml");
  EXPECT_EQ(out.status, 2) << out.output;
}

// A session whose [subject] names a static take that is not there: exit 2 naming session.toml.
TEST(CliSubject, AMissingStaticTakeNamesSessionToml) {
  const fs::path dir = testing::TempDir() / "session";
  ASSERT_EQ(Hamilton("synth --preset tiny --out " + dir.string()).status, 0);
  fs::remove_all(dir / "static");
  const Result r = Hamilton("calibrate-subject " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("session.toml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[subject].static"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hamilton
