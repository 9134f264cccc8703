#include "report/angles_csv.h"

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton::report {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& text) {
  const fs::path path = testing::TempDir() / "angles.csv";
  std::ofstream(path) << text;
  return path;
}

TEST(ReadAnglesCsvCharts, GroupsComponentsByAngleAndKeepsEmptyCellsEmpty) {
  const fs::path path = Write(
      "frame,time_s,LHipAngles_x,LHipAngles_y,LHipAngles_z,RKneeAngles_x\n"
      "0,0,1,2,3,40\n1,0.01,,,,41\n2,0.02,4,5,6,42\n");
  const std::vector<Chart> charts = ReadAnglesCsvCharts(path, 100.0, 1000);
  ASSERT_EQ(charts.size(), 2u);
  EXPECT_EQ(charts[0].title, "LHipAngles");
  EXPECT_EQ(charts[0].names, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_FLOAT_EQ(charts[0].series[2][2], 6.0f);
  EXPECT_TRUE(std::isnan(charts[0].series[0][1]));
  EXPECT_EQ(charts[1].title, "RKneeAngles");
  EXPECT_FLOAT_EQ(charts[1].series[0][1], 41.0f);
}

TEST(ReadAnglesCsvCharts, NamesTheLineOfABadCell) {
  const fs::path path = Write("frame,time_s,A_x\n0,0,1\n1,0.01,abc\n");
  try {
    ReadAnglesCsvCharts(path, 100.0, 1000);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
}

TEST(ReadAnglesCsvCharts, RefusesAnotherHeader) {
  EXPECT_THROW(ReadAnglesCsvCharts(Write("time,A_x\n0,1\n"), 100.0, 1000), InputError);
}

}  // namespace
}  // namespace hamilton::report
