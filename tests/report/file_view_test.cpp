#include "report/file_view.h"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/io/bvh.h"
#include "core/io/trc.h"
#include "tests/report/report_testing.h"
#include "tests/testing.h"

namespace hamilton::report {
namespace {

namespace fs = std::filesystem;

TEST(CollectFileView, ShowsTheMarkersOfATrc) {
  const Skeleton skeleton = testing::ReportSkeleton();
  const MarkerTrajectories markers =
      testing::ReportMarkers(skeleton, testing::ReportMotion(skeleton));
  const fs::path path = testing::TempDir() / "take.trc";
  WriteTrc(path, markers);
  const Report report = CollectFileView(path);
  EXPECT_EQ(report.scene.marker_labels, markers.labels);
  EXPECT_EQ(report.scene.num_frames, markers.num_frames);
  EXPECT_NEAR(report.scene.marker_positions[3 * markers.Index(5, 0) + 2], markers.At(5, 0).z(),
              1e-5);
  ASSERT_EQ(report.sections.size(), 1u);
  EXPECT_EQ(report.sections[0].grids.size(), 1u);
}

// A two-joint BVH in centimetres, Y up: the root at 100 cm height, a child 50 cm above it.
const char* kBvh =
    "HIERARCHY\nROOT hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation "
    "Xrotation Yrotation\n JOINT chest\n {\n  OFFSET 0 50 0\n  CHANNELS 3 Zrotation Xrotation "
    "Yrotation\n  End Site\n  {\n   OFFSET 0 20 0\n  }\n }\n}\nMOTION\nFrames: 2\nFrame Time: "
    "0.01\n0 100 0 0 0 0 0 0 0\n10 100 0 0 0 0 0 0 0\n";

TEST(CollectFileView, DrawsABvhSkeletonZUpInMetres) {
  const fs::path path = testing::TempDir() / "two.bvh";
  std::ofstream(path) << kBvh;
  const Report report = CollectFileView(path);
  const Scene& scene = report.scene;
  EXPECT_EQ(scene.segment_names, (std::vector<std::string>{"hips", "chest", "chest_End"}));
  EXPECT_EQ(scene.segment_parents, (std::vector<int>{-1, 0, 1}));
  EXPECT_DOUBLE_EQ(scene.rate_hz, 100.0);
  ASSERT_EQ(scene.segment_positions.size(), 2u * 3u * 3u);
  EXPECT_NEAR(scene.segment_positions[3 * 1 + 2], 1.5, 1e-6);  // chest: 150 cm up, Z up
  EXPECT_NEAR(scene.segment_positions[9 + 0], 0.1, 1e-6);      // frame 1: hips 10 cm along x
  EXPECT_TRUE(scene.marker_labels.empty());
}

TEST(CollectFileView, ChartsThePlugInGaitAnglesOfAC3d) {
  HAMILTON_REQUIRE_SHARED(path, "c3d/btk-pig/PiG_Motion-FlatFoot-Full.c3d");
  const Report report = CollectFileView(path);
  ASSERT_EQ(report.sections.size(), 2u);
  const Section& angles = report.sections[1];
  std::vector<std::string> titles;
  for (const Chart& chart : angles.charts) titles.push_back(chart.title);
  EXPECT_NE(std::find(titles.begin(), titles.end(), "LKneeAngles"), titles.end());
  for (const std::string& label : report.scene.marker_labels) {
    EXPECT_EQ(std::find(titles.begin(), titles.end(), label), titles.end()) << label;
  }
  EXPECT_NE(std::find(report.scene.marker_labels.begin(), report.scene.marker_labels.end(), "LASI"),
            report.scene.marker_labels.end());
  // A knee flexes in walking: tens of degrees of range.
  const Chart& knee =
      angles.charts[std::find(titles.begin(), titles.end(), "LKneeAngles") - titles.begin()];
  float low = 1e9f, high = -1e9f;
  for (const float v : knee.series[0])
    if (std::isfinite(v)) low = std::min(low, v), high = std::max(high, v);
  EXPECT_GT(high - low, 30.0f);
}

TEST(CollectFileView, RefusesOtherExtensions) {
  const fs::path path = testing::TempDir() / "take.csv";
  std::ofstream(path) << "x\n";
  EXPECT_THROW(CollectFileView(path), InputError);
  EXPECT_THROW(CollectFileView(testing::TempDir() / "absent.c3d"), InputError);
}

}  // namespace
}  // namespace hamilton::report
