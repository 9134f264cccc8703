// `hamilton calibrate-subject STATIC --functional TRIAL...` on bad functional trials: exit 2 and a
// message naming the trial, nothing written.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "tests/app/cli_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;
using testing::Hamilton;
using testing::Result;

constexpr const char* kStatic = "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d";

// A two-segment rest-pose model whose left hip is a SCoRE point, its thigh moving with three of
// Plug-in Gait's leg markers (enough for a rigid fit).
constexpr const char* kModel = R"(
[model]
name = "hip-only"
[[segment]]
name = "pelvis"
markers = ["LASI", "RASI", "LPSI", "RPSI"]
frame = { method = "world", origin = "PelvisOrigin" }
[[segment]]
name = "thigh_l"
parent = "pelvis"
markers = ["LTHI", "LKNE", "LANK"]
frame = { method = "world", origin = "LHJC" }
[[point]]
name = "PelvisOrigin"
method = "midpoint"
of = ["LASI", "RASI", "LPSI", "RPSI"]
[[point]]
name = "LHJC"
method = "score"
parent = "pelvis"
child = "thigh_l"
fallback = { method = "harrington", pelvis = ["LASI", "RASI", "LPSI", "RPSI"], side = "left" }
)";

TEST(CliFunctional, ATrialWithoutHipMotionExits2NamingIt) {
  HAMILTON_REQUIRE_SHARED(static_trial, kStatic);
  const fs::path dir = testing::TempDir();
  testing::WriteText(dir / "hip.toml", kModel);
  const fs::path out = dir / "skeleton.toml";
  // The static trial itself as the functional one: the subject stands still.
  const Result r = Hamilton("calibrate-subject " + static_trial.string() + " --model " +
                            (dir / "hip.toml").string() + " --functional " + static_trial.string() +
                            " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(static_trial.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("too little motion"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));

  const Result ok = Hamilton("calibrate-subject " + static_trial.string() + " --model " +
                             (dir / "hip.toml").string() + " --out " + out.string());
  EXPECT_EQ(ok.status, 0) << ok.output;
  EXPECT_NE(ok.output.find("LHJC   harrington, the model's fallback"), std::string::npos)
      << ok.output;
}

TEST(CliFunctional, ATrialLackingTheSegmentsMarkersExits2NamingIt) {
  HAMILTON_REQUIRE_SHARED(static_trial, kStatic);
  const fs::path out = testing::TempDir() / "skeleton.toml";
  // cgm1-lower's thigh carries two markers (LTHI, LKNE): SCoRE needs a third (a cluster named in
  // the model's child_markers).
  const Result r =
      Hamilton("calibrate-subject " + static_trial.string() + " --model cgm1-lower --functional " +
               static_trial.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(static_trial.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("needs at least 3 markers moving with LeftThigh"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(out));

  const Result missing =
      Hamilton("calibrate-subject " + static_trial.string() +
               " --model cgm1-lower --functional nothing.c3d --out " + out.string());
  EXPECT_EQ(missing.status, 2) << missing.output;
  EXPECT_NE(missing.output.find("nothing.c3d"), std::string::npos) << missing.output;
}

// A session's [subject] functional trials: labelled files relative to the session, checked as on
// the command line.
TEST(CliFunctional, SessionFunctionalTrialsAreNamedBySessionToml) {
  HAMILTON_REQUIRE_SHARED(static_trial, kStatic);
  const fs::path dir = testing::TempDir() / "session";
  fs::create_directories(dir);
  fs::copy_file(static_trial, dir / "static.c3d");
  const std::string head =
      "[session]\nrate_hz = 100.0\ncameras = [\"a\", \"b\"]\n[subject]\nmodel = "
      "\"cgm1-lower\"\nstatic = \"static.c3d\"\n";
  testing::WriteText(dir / "session.toml", head + "functional = [\"gone.c3d\"]\n");
  const Result gone = Hamilton("calibrate-subject " + dir.string());
  EXPECT_EQ(gone.status, 2) << gone.output;
  EXPECT_NE(gone.output.find("session.toml"), std::string::npos) << gone.output;
  EXPECT_NE(gone.output.find("[subject].functional"), std::string::npos) << gone.output;
  EXPECT_NE(gone.output.find("gone.c3d"), std::string::npos) << gone.output;

  testing::WriteText(dir / "session.toml", head + "functional = [\"static.c3d\"]\n");
  const Result thigh = Hamilton("calibrate-subject " + dir.string());
  EXPECT_EQ(thigh.status, 2) << thigh.output;
  EXPECT_NE(thigh.output.find((dir / "static.c3d").string()), std::string::npos) << thigh.output;
  EXPECT_NE(thigh.output.find("needs at least 3 markers moving with LeftThigh"), std::string::npos)
      << thigh.output;
  EXPECT_FALSE(fs::exists(dir / "skeleton.toml"));
}

}  // namespace
}  // namespace hamilton
