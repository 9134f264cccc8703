// A lab's single sacral marker: `hamilton calibrate-subject` and `hamilton solve` on copies of
// Vicon's Plug-in Gait files in which LPSI and RPSI are replaced by SACR at their midpoint give
// the angles of the originals (cgm1-lower, direct mode), and IK mode solves them.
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

constexpr const char* kStatic = "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d";
constexpr const char* kMotion = "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d";

// The file with LPSI's samples replaced by the PSIS midpoint (float32, as C3D stores it) and
// relabelled SACR, and RPSI relabelled XPSI (a marker no model knows); PROCESSING kept.
void WriteSacrumCopy(const fs::path& from, const fs::path& to) {
  C3dFile file = ReadC3d(from);
  std::vector<std::string> labels = file.Find("POINT", "LABELS")->Strings();
  const auto at = [&labels](const char* name) {
    return static_cast<int>(std::find(labels.begin(), labels.end(), name) - labels.begin());
  };
  const int l = at("LPSI"), r = at("RPSI");
  ASSERT_LT(l, static_cast<int>(labels.size()));
  ASSERT_LT(r, static_cast<int>(labels.size()));
  for (int f = 0; f < file.num_frames; ++f) {
    C3dPoint& a = file.points[static_cast<size_t>(f) * file.num_points + l];
    const C3dPoint& b = file.points[static_cast<size_t>(f) * file.num_points + r];
    if (!a.Valid() || !b.Valid()) {
      a.residual = -1.0f;
      continue;
    }
    a.x = (a.x + b.x) / 2.0f;
    a.y = (a.y + b.y) / 2.0f;
    a.z = (a.z + b.z) / 2.0f;
  }
  labels[l] = "SACR";
  labels[r] = "XPSI";
  file.Set("POINT", C3dParameter::Strings("LABELS", labels));
  WriteC3d(to, file);
}

AngleTable CalibrateAndSolve(const fs::path& dir, const fs::path& static_trial,
                             const fs::path& motion, const std::string& method) {
  const Result cal =
      Hamilton("calibrate-subject " + static_trial.string() + " --model cgm1-lower --subject " +
               (dir / "subject.toml").string() + " --out " + (dir / (method + ".toml")).string());
  EXPECT_EQ(cal.status, 0) << cal.output;
  const Result solve =
      Hamilton("solve " + motion.string() + " --skeleton " + (dir / (method + ".toml")).string() +
               " --out " + (dir / method).string() + " --method " + method);
  EXPECT_EQ(solve.status, 0) << solve.output;
  return ReadAnglesCsv(dir / method / "angles.csv");
}

// The midpoint rounded to float32 moves SACR by up to half a float32 step of ~1000 mm, 3e-5 mm,
// which turns the pelvis (SACR about 100 mm from the ASIS line) by about 3e-7 rad, 2e-5 degrees.
constexpr double kFloatRoundingDeg = 1e-4;

TEST(CliSacrum, SacrumCopiesGiveTheAnglesOfTheOriginals) {
  HAMILTON_REQUIRE_SHARED(static_trial, kStatic);
  HAMILTON_REQUIRE_SHARED(motion, kMotion);
  const fs::path dir = testing::TempDir();
  testing::WriteText(dir / "subject.toml", "[subject]\nMarkerDiameter = 16\nFlatFoot = true\n");
  fs::create_directories(dir / "sacr");
  WriteSacrumCopy(static_trial, dir / "sacr" / "static.c3d");
  WriteSacrumCopy(motion, dir / "sacr" / "motion.c3d");
  testing::WriteText(dir / "sacr" / "subject.toml",
                     "[subject]\nMarkerDiameter = 16\nFlatFoot = true\n");
  const AngleTable psis = CalibrateAndSolve(dir, static_trial, motion, "direct");
  const AngleTable sacr = CalibrateAndSolve(dir / "sacr", dir / "sacr" / "static.c3d",
                                            dir / "sacr" / "motion.c3d", "direct");
  ASSERT_EQ(sacr.names, psis.names);
  ASSERT_EQ(sacr.values.size(), psis.values.size());
  double worst = 0.0;
  int compared = 0;
  for (size_t i = 0; i < psis.values.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(std::isfinite(psis.values[i][c]), std::isfinite(sacr.values[i][c])) << i;
      if (!std::isfinite(psis.values[i][c])) continue;
      worst = std::max(worst, std::abs(psis.values[i][c] - sacr.values[i][c]));
      ++compared;
    }
  std::printf("%d angle components, largest difference %.2g deg\n", compared, worst);
  EXPECT_GT(compared, 5000);
  EXPECT_LT(worst, kFloatRoundingDeg);

  const AngleTable ik = CalibrateAndSolve(dir / "sacr", dir / "sacr" / "static.c3d",
                                          dir / "sacr" / "motion.c3d", "ik");
  EXPECT_EQ(ik.num_frames(), 315);
  const std::vector<std::string> solved =
      ReadC3d(dir / "sacr" / "ik" / "solved.c3d").Find("POINT", "LABELS")->Strings();
  EXPECT_NE(std::find(solved.begin(), solved.end(), "SACR"), solved.end());
}

}  // namespace
}  // namespace hamilton
