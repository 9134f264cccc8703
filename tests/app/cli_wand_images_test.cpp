// A wand take recorded as images: `hamilton synth --images` renders the wand and L-frame frames,
// `hamilton calibrate` detects their blobs (calibration/wand/<camera>.csv, .../lframe/...) and
// calibrates from them, as from a stage that delivers pixels.
#include <cstdlib>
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

// The number after "key": {"mean": in evaluate's JSON, or NaN.
double JsonMean(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": {\"mean\": ");
  if (at == std::string::npos) return NAN;
  return std::strtod(json.c_str() + json.find(": ", json.find("mean", at)) + 2, nullptr);
}

// The bar for a wand calibration of `small` from centroids (camera centres under 1 mm
// mean; focal lengths within 0.05 %) holds from pixels too: rendered centroids are more precise
// (about 0.02 px RMS) than the 0.2 px noise of the centroid files.
TEST(CliWandImages, WandTakeAsImagesCalibratesTheRig) {
  const fs::path dir = testing::TempDir() / "wand_images";
  const Result synth = Hamilton(
      "synth --preset tiny --calibration wand --images --wand-frames 100 --duration 0.25 "
      "--out " +
      dir.string());
  ASSERT_EQ(synth.status, 0) << synth.output;
  EXPECT_TRUE(fs::exists(dir / "calibration" / "wand" / "cam_06" / "000099.png"));
  EXPECT_TRUE(fs::exists(dir / "calibration" / "lframe" / "cam_01" / "000009.png"));
  EXPECT_FALSE(fs::exists(dir / "calibration" / "wand" / "cam_01.csv"));
  const Result calibrate = Hamilton("calibrate " + dir.string());
  ASSERT_EQ(calibrate.status, 0) << calibrate.output;
  EXPECT_NE(calibrate.output.find("wand: blobs detected in the images of 6 cameras, 100 frames"),
            std::string::npos)
      << calibrate.output;
  EXPECT_NE(calibrate.output.find("L-frame: 4 markers matched"), std::string::npos)
      << calibrate.output;
  EXPECT_TRUE(fs::exists(dir / "calibration" / "wand" / "cam_01.csv"));
  const Result evaluate = Hamilton("evaluate --json " + dir.string());
  ASSERT_EQ(evaluate.status, 0) << evaluate.output;
  EXPECT_LT(JsonMean(evaluate.output, "camera_position_error_mm"), 1.0) << evaluate.output;
  EXPECT_LT(JsonMean(evaluate.output, "focal_error_pct"), 0.05) << evaluate.output;
}

}  // namespace
}  // namespace hamilton
