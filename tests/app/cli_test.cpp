// The `hamilton` program as a user meets it: exit statuses, messages that name the file and the
// place, and outputs left untouched when a command fails.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "core/io/calibration_toml.h"
#include "core/io/markers_io.h"
#include "core/io/trc.h"
#include "tests/app/cli_testing.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

using testing::Hamilton;
using testing::Result;
using testing::WriteText;

TEST(Cli, HelpExitsZeroAndListsEverySubcommand) {
  const Result r = Hamilton("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* sub :
       {"synth", "calibrate", "calibrate-camera", "reconstruct", "calibrate-subject", "solve",
        "run", "evaluate", "convert", "info", "batch", "fill", "filter", "report", "view"})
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

TEST(Cli, InfoCountsMarkersApartFromPlugInGaitOutputs) {
  HAMILTON_REQUIRE_SHARED(source, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const Result r = Hamilton("info " + source.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("\nmarkers: 35\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("points: 193 (model outputs besides the markers: 26 angles, 20 forces, "
                          "18 moments, 16 powers, 76 segment-frame points, 2 centre of mass)"),
            std::string::npos)
      << r.output;
  // The gap table lists markers only.
  EXPECT_EQ(r.output.find("  LKneeAngles "), std::string::npos) << r.output;
}

TEST(Cli, ConvertC3dToTrcKeepsMarkersUnlessAskedForAllPoints) {
  HAMILTON_REQUIRE_SHARED(source, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const fs::path dir = testing::TempDir();
  const Result markers = Hamilton("convert " + source.string() + " " + (dir / "m.trc").string());
  ASSERT_EQ(markers.status, 0) << markers.output;
  EXPECT_NE(markers.output.find("158 model outputs"), std::string::npos) << markers.output;
  EXPECT_NE(Hamilton("info " + (dir / "m.trc").string()).output.find("markers: 35\n"),
            std::string::npos);
  ASSERT_EQ(
      Hamilton("convert --all-points " + source.string() + " " + (dir / "a.trc").string()).status,
      0);
  EXPECT_NE(Hamilton("info " + (dir / "a.trc").string()).output.find("markers: 193\n"),
            std::string::npos);
}

TEST(Cli, FillAndFilterALabelledTrc) {
  const fs::path dir = testing::TempDir();
  MarkerTrajectories t;
  t.rate_hz = 100.0;
  t.labels = {"A", "B"};
  t.Resize(100);
  for (int f = 0; f < 100; ++f)
    for (int m = 0; m < 2; ++m)
      if (m == 1 || f < 40 || f > 44) t.Set(f, m, Eigen::Vector3d(0.01 * f, m, 1.0), 0.0f);
  WriteTrc(dir / "in.trc", t);
  const std::string in = (dir / "in.trc").string(), out = (dir / "out.trc").string();
  const Result fill = Hamilton("fill " + in + " " + out + " --max-gap 0.1");
  EXPECT_EQ(fill.status, 0) << fill.output;
  EXPECT_NE(fill.output.find("filled by spline"), std::string::npos) << fill.output;
  EXPECT_TRUE(fs::exists(dir / "out.fills.csv"));
  const Result donor = Hamilton("fill " + in + " " + out + " --method pattern --donor RASI");
  EXPECT_EQ(donor.status, 2) << donor.output;
  EXPECT_NE(donor.output.find("RASI"), std::string::npos) << donor.output;
  EXPECT_EQ(Hamilton("fill " + in + " " + out + " --method model").status, 2);
  const Result model = Hamilton("fill " + in + " " + out + " --method model --model cgm1");
  EXPECT_EQ(model.status, 2) << model.output;
  EXPECT_NE(model.output.find("calibrate-subject"), std::string::npos) << model.output;
  const Result filter = Hamilton("filter " + in + " " + out + " --butterworth 6");
  EXPECT_EQ(filter.status, 0) << filter.output;
  EXPECT_NE(filter.output.find("runs filtered          3"), std::string::npos) << filter.output;
  const Result neither = Hamilton("filter " + in + " " + out);
  EXPECT_EQ(neither.status, 2) << neither.output;
  EXPECT_NE(neither.output.find("--gcv"), std::string::npos) << neither.output;
  const Result high = Hamilton("filter " + in + " " + out + " --butterworth 50");
  EXPECT_EQ(high.status, 2) << high.output;
  EXPECT_NE(high.output.find("in.trc"), std::string::npos) << high.output;
}

// The model fill on a lab's trial (docs/gap_filling.md): Plug-in Gait's subject calibrated from
// its static trial, a 0.5 s gap cut into a head marker of the motion trial (a segment with three
// other markers, as the bar of issue 10 asks).
TEST(Cli, FillByTheModelOfACalibratedSubject) {
  HAMILTON_REQUIRE_SHARED(static_trial, "c3d/btk-pig/PiG_Calibration-FlatFoot-Full.c3d");
  HAMILTON_REQUIRE_SHARED(motion, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const fs::path dir = testing::TempDir();
  const std::string skeleton = (dir / "skeleton.toml").string();
  const Result calibrated =
      Hamilton("calibrate-subject " + static_trial.string() + " --model cgm1 --out " + skeleton);
  ASSERT_EQ(calibrated.status, 0) << calibrated.output;
  const MarkerTrajectories truth = ReadMarkersOnly(motion);
  MarkerTrajectories cut = truth;
  int head = 0;
  while (cut.labels[head] != "LFHD") ++head;
  for (int f = 100; f < 150; ++f) cut.Set(f, head, Eigen::Vector3d::Constant(NAN), -1.0f);
  WriteTrc(dir / "in.trc", cut);
  const Result fill =
      Hamilton("fill " + (dir / "in.trc").string() + " " + (dir / "out.trc").string() +
               " --method model --max-gap 0.5 --skeleton " + skeleton);
  ASSERT_EQ(fill.status, 0) << fill.output;
  EXPECT_NE(fill.output.find("filled by model"), std::string::npos) << fill.output;
  const MarkerTrajectories out = ReadMarkerTrajectories(dir / "out.trc");
  double sum = 0.0;
  for (int f = 100; f < 150; ++f) sum += (out.At(f, head) - truth.At(f, head)).squaredNorm();
  // The bar of issue 10: within 5 mm RMS at 0.5 s.
  EXPECT_LT(std::sqrt(sum / 50.0), 0.005);
}

// `hamilton run` reconstructs a take longer than --window window by window, as `hamilton
// reconstruct` does (the same bytes), and says that the labelling from the solved pose, which
// needs the whole take, is left out.
TEST(Cli, RunGoesWindowByWindowAsReconstructDoes) {
  const fs::path dir = testing::TempDir() / "run_windows";
  fs::remove_all(dir);
  const Result synth = Hamilton("synth --preset tiny --out " + dir.string());
  ASSERT_EQ(synth.status, 0) << synth.output;
  const std::string windows = " --window 0.4 --overlap 0.25";
  const Result run = Hamilton("run " + dir.string() + windows + " --no-report");
  ASSERT_EQ(run.status, 0) << run.output;
  EXPECT_NE(run.output.find("3 windows of 0.4 s"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("relabel      skipped: a windowed take"), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("solve        120 frames"), std::string::npos) << run.output;
  const std::string c3d = ReadFileToString(dir / "results" / "markers.c3d");
  ASSERT_FALSE(c3d.empty());
  const Result reconstruct = Hamilton("reconstruct " + dir.string() + windows);
  ASSERT_EQ(reconstruct.status, 0) << reconstruct.output;
  EXPECT_EQ(ReadFileToString(dir / "results" / "markers.c3d"), c3d);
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

TEST(Cli, ReportAndViewRefuseBadInputWithStatusTwo) {
  const fs::path dir = testing::TempDir();
  const Result report = Hamilton("report " + dir.string());
  EXPECT_EQ(report.status, 2) << report.output;
  EXPECT_NE(report.output.find("session.toml"), std::string::npos) << report.output;
  WriteText(dir / "take.txt", "x\n");
  const Result view = Hamilton("view " + (dir / "take.txt").string() + " --no-open");
  EXPECT_EQ(view.status, 2) << view.output;
  EXPECT_NE(view.output.find(".c3d, .trc or .bvh"), std::string::npos) << view.output;
}

TEST(Cli, ViewWritesOnePageThatLoadsNothingFromElsewhere) {
  const fs::path dir = testing::TempDir();
  MarkerTrajectories take;
  take.rate_hz = 100.0;
  take.labels = {"A"};
  take.Resize(2);
  take.Set(0, 0, Eigen::Vector3d(0.001, 0.002, 0.003), 0.0005f);
  take.Set(1, 0, Eigen::Vector3d(0.004, 0.005, 0.006), 0.0005f);
  WriteTrc(dir / "take.trc", take);
  const fs::path page = dir / "view.html";
  const Result r =
      Hamilton("view " + (dir / "take.trc").string() + " --out " + page.string() + " --no-open");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(page.string()), std::string::npos) << r.output;
  const std::string html = ReadFileToString(page);
  EXPECT_NE(html.find("id=\"hamilton-data\""), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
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
  // The figures per camera and the wand-length histogram, for the report.
  const CalibrationFigures figures = ReadCalibrationToml(dir / "results" / "calibration.toml");
  EXPECT_EQ(figures.method, "wand");
  ASSERT_EQ(figures.cameras.size(), 6u);
  EXPECT_EQ(figures.cameras[5].coverage_png, "results/wand_coverage_cam_06.png");
  EXPECT_GT(figures.cameras[0].points_used, 0);
  int histogram_frames = 0;
  for (int count : figures.wand_length_histogram.counts) histogram_frames += count;
  EXPECT_EQ(histogram_frames, figures.wand_length_frames);
  EXPECT_GT(figures.wand_length_frames, 0);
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
