// The `hamilton` program as a user meets it: exit statuses, messages that name the file and the
// place, and outputs left untouched when a command fails.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

Result Hamilton(const std::string& arguments) {
  const std::string command = std::string(HAMILTON_PROGRAM) + " " + arguments + " 2>&1";
  Result result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  char buffer[4096];
  size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

TEST(Cli, HelpExitsZeroAndListsEverySubcommand) {
  const Result r = Hamilton("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* sub : {"synth", "calibrate", "calibrate-camera", "reconstruct", "solve", "run",
                          "evaluate", "convert", "info"})
    EXPECT_NE(r.output.find(sub), std::string::npos) << sub;
}

TEST(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(Hamilton("").status, 2);
  EXPECT_EQ(Hamilton("no-such-command").status, 2);
  EXPECT_EQ(Hamilton("convert only-one-argument.c3d").status, 2);
  // Options that contradict each other are bad input too, named, not an internal error.
  const Result radii =
      Hamilton("reconstruct " + testing::TempDir().string() + " --min-radius 3 --max-radius 2");
  EXPECT_EQ(radii.status, 2) << radii.output;
  EXPECT_NE(radii.output.find("max_radius_px"), std::string::npos) << radii.output;
  EXPECT_EQ(Hamilton("calibrate " + testing::TempDir().string() + " --stride 0").status, 2);
  EXPECT_EQ(Hamilton("reconstruct " + testing::TempDir().string() + " --threshold 300").status, 2);
}

TEST(Cli, InvalidOptionsAreBadInputNamedOptions) {
  // Every command reports an Options struct's Check() the same way: "options: <problem>".
  const Result solve = Hamilton("solve " + testing::TempDir().string() + " --max-iterations 0");
  EXPECT_EQ(solve.status, 2) << solve.output;
  EXPECT_NE(solve.output.find("options: IkOptions::max_iterations must be >= 1"), std::string::npos)
      << solve.output;
  const Result radii =
      Hamilton("reconstruct " + testing::TempDir().string() + " --min-radius 3 --max-radius 2");
  EXPECT_EQ(radii.status, 2) << radii.output;
  EXPECT_NE(radii.output.find("options: "), std::string::npos) << radii.output;
}

TEST(Cli, TruncatedC3dIsBadInputNamingTheFileAndByte) {
  HAMILTON_REQUIRE_SHARED(source, "c3d/c3d.org/sample01/Eb015pi.c3d");
  const fs::path dir = testing::TempDir();
  const std::string bytes = ReadFileToString(source);
  const fs::path truncated = dir / "truncated.c3d";
  WriteText(truncated, bytes.substr(0, 700));
  const Result r = Hamilton("info " + truncated.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("truncated.c3d"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("byte"), std::string::npos) << r.output;
}

TEST(Cli, FailedConvertLeavesTheExistingOutputUntouched) {
  const fs::path dir = testing::TempDir();
  const fs::path bad = dir / "bad.trc";
  WriteText(bad, "PathFileType\t4\t(X/Y/Z)\tbad.trc\nDataRate\tUnits\nnot-a-number\tmm\n");
  const fs::path out = dir / "out.c3d";
  WriteText(out, "precious");
  const Result r = Hamilton("convert " + bad.string() + " " + out.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("bad.trc"), std::string::npos) << r.output;
  EXPECT_EQ(ReadFileToString(out), "precious");
  // No temporary file is left behind either.
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2);
}

TEST(Cli, MalformedSessionTomlNamesTheLine) {
  const fs::path dir = testing::TempDir();
  WriteText(dir / "session.toml", "[session]\nname = \"x\"\nrate_hz = = 240\n");
  const Result r = Hamilton("reconstruct " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("session.toml"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 3"), std::string::npos) << r.output;
}

TEST(Cli, NanInACentroidFileIsBadInput) {
  const fs::path dir = testing::TempDir() / "session";
  ASSERT_EQ(Hamilton("synth --preset tiny --out " + dir.string()).status, 0);
  fs::copy_file(dir / "truth" / "rig.toml", dir / "rig.toml");
  WriteText(dir / "capture" / "cam_02.csv", "frame,x,y,radius\n0,nan,12.5,3\n");
  const Result r = Hamilton("reconstruct " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("cam_02.csv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
}

TEST(Cli, ConvertC3dToTrcAndBackKeepsThePoints) {
  HAMILTON_REQUIRE_SHARED(source, "c3d/c3d.org/sample01/Eb015pi.c3d");
  const fs::path dir = testing::TempDir();
  ASSERT_EQ(Hamilton("convert " + source.string() + " " + (dir / "a.trc").string()).status, 0);
  ASSERT_EQ(Hamilton("convert " + (dir / "a.trc").string() + " " + (dir / "b.c3d").string()).status,
            0);
  const Result info = Hamilton("info " + (dir / "b.c3d").string());
  EXPECT_EQ(info.status, 0) << info.output;
  const Result original = Hamilton("info " + source.string());
  // Same markers and frames in the converted file as in the original.
  auto line = [](const std::string& text, const std::string& key) {
    const size_t at = text.find(key);
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  EXPECT_EQ(line(info.output, "markers:"), line(original.output, "markers:"));
  EXPECT_EQ(line(info.output, "frames:"), line(original.output, "frames:"));
}

TEST(Cli, InfoOnASessionFolder) {
  HAMILTON_REQUIRE_SHARED(session, "sessions/ballet-8cam");
  const Result r = Hamilton("info " + session.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("cameras: cam_01"), std::string::npos) << r.output;
  // Each camera's takes: the ballet session has centroid files and no calibration take.
  EXPECT_NE(r.output.find("cam_08: calibration none; capture cam_08.csv"), std::string::npos)
      << r.output;
}

// A wand session calibrates from the wand and the L-frame and reconstructs without a [board].
TEST(Cli, WandSessionCalibratesAndReconstructs) {
  const fs::path dir = testing::TempDir() / "wand";
  const Result synth =
      Hamilton("synth --preset tiny --calibration wand --wand-frames 300 --out " + dir.string());
  ASSERT_EQ(synth.status, 0) << synth.output;
  EXPECT_FALSE(fs::exists(dir / "calibration" / "cam_01.corners.csv"));
  const Result calibrate = Hamilton("calibrate " + dir.string());
  EXPECT_EQ(calibrate.status, 0) << calibrate.output;
  EXPECT_NE(calibrate.output.find("wand length"), std::string::npos) << calibrate.output;
  EXPECT_NE(calibrate.output.find("L-frame: 4 markers matched"), std::string::npos)
      << calibrate.output;
  EXPECT_TRUE(fs::exists(dir / "rig.toml"));
  EXPECT_TRUE(fs::exists(dir / "results" / "wand_coverage_cam_06.png"));
  const Result reconstruct = Hamilton("reconstruct " + dir.string());
  EXPECT_EQ(reconstruct.status, 0) << reconstruct.output;
}

TEST(Cli, AWandSessionWithAWrongLFrameNamesTheFolder) {
  const fs::path dir = testing::TempDir() / "wand";
  ASSERT_EQ(
      Hamilton("synth --preset tiny --calibration wand --wand-frames 200 --out " + dir.string())
          .status,
      0);
  std::string text;
  {
    std::ifstream in(dir / "session.toml");
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const size_t at = text.find("[lframe]");
  ASSERT_NE(at, std::string::npos);
  WriteText(dir / "session.toml",
            text.substr(0, at) + "[lframe]\nmarkers_m = [[0, 0, 0], [0.6, 0, 0], [0, 0.6, 0]]\n" +
                text.substr(text.find("[intrinsics]")));
  const Result r = Hamilton("calibrate " + dir.string());
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find((dir / "calibration" / "lframe").string()), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("L-frame not found"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace hamilton
