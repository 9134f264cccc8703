// angles.csv: WriteAnglesCsv read back by ReadAnglesCsv (empty cells for NaN), and
// AnglesCsvStreamWriter writing WriteAnglesCsv's bytes in chunks through a temporary file.

#include "core/io/angles_csv.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "core/io/atomic_file.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

namespace fs = std::filesystem;

AngleTable RandomTable(int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-180.0, 180.0);
  AngleTable table;
  table.rate_hz = 100.0;
  table.names = {"LHipAngles", "RKneeAngles"};
  for (int i = 0; i < frames * 2; ++i)
    table.values.emplace_back(angle(rng), angle(rng), angle(rng));
  table.values[3].y() = std::numeric_limits<double>::quiet_NaN();  // an empty cell
  return table;
}

TEST(AnglesCsv, ReadsBackWhatItWrites) {
  const fs::path path = testing::TempDir() / "angles.csv";
  const AngleTable table = RandomTable(40, 1);
  WriteAnglesCsv(path, table);
  const AngleTable read = ReadAnglesCsv(path);
  EXPECT_EQ(read.names, table.names);
  EXPECT_NEAR(read.rate_hz, table.rate_hz, 1e-9);
  ASSERT_EQ(read.values.size(), table.values.size());
  EXPECT_TRUE(std::isnan(read.values[3].y()));
  EXPECT_EQ(read.values[5], table.values[5]);  // doubles written round-trip exact
}

TEST(AnglesCsvStreamWriter, WritesWriteAnglesCsvsBytesInChunks) {
  const fs::path dir = testing::TempDir();
  const AngleTable table = RandomTable(40, 2);
  WriteAnglesCsv(dir / "whole.csv", table);
  for (int chunk : {1, 7, 40, 100}) {
    fs::remove(dir / "stream.csv");
    AnglesCsvStreamWriter writer(dir / "stream.csv", table.names, table.rate_hz);
    for (int f = 0; f < 40; f += chunk) {
      const auto begin = table.values.begin() + 2 * f;
      writer.Append({begin, begin + 2 * std::min(chunk, 40 - f)});
    }
    EXPECT_EQ(writer.frames_written(), 40);
    EXPECT_FALSE(fs::exists(dir / "stream.csv"));  // a temporary file until Finish
    writer.Finish();
    EXPECT_EQ(ReadFileToString(dir / "stream.csv"), ReadFileToString(dir / "whole.csv")) << chunk;
  }
}

TEST(AnglesCsvStreamWriter, RefusesARateAndValuesThatAreNotWholeFrames) {
  const fs::path dir = testing::TempDir();
  EXPECT_THROW(AnglesCsvStreamWriter(dir / "a.csv", {"A"}, 0.0), std::invalid_argument);
  AnglesCsvStreamWriter writer(dir / "b.csv", {"A", "B"}, 100.0);
  EXPECT_THROW(writer.Append({Eigen::Vector3d::Zero()}), std::invalid_argument);
}

}  // namespace
}  // namespace hamilton
