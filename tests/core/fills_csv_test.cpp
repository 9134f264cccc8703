#include "core/io/fills_csv.h"

#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/testing.h"

namespace hamilton {
namespace {

void WriteText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(FillsCsv, RoundTripAndHeader) {
  const std::filesystem::path path = testing::TempDir() / "fills.csv";
  const std::vector<FillRecord> fills = {{"LASI", 10, 14, "spline"}, {"R.SH1", 0, 49, "rigid"}};
  WriteFillsCsv(path, fills);
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "marker,first_frame,last_frame,method");
  const std::vector<FillRecord> back = ReadFillsCsv(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].marker, "R.SH1");
  EXPECT_EQ(back[1].first_frame, 0);
  EXPECT_EQ(back[1].last_frame, 49);
  EXPECT_EQ(back[1].method, "rigid");
  WriteFillsCsv(path, {});
  EXPECT_TRUE(ReadFillsCsv(path).empty());
}

TEST(FillsCsv, BadRecordsLeaveTheOldFile) {
  const std::filesystem::path path = testing::TempDir() / "fills.csv";
  WriteFillsCsv(path, {{"A", 1, 2, "spline"}});
  EXPECT_THROW(WriteFillsCsv(path, {{"A,B", 1, 2, "spline"}}), std::invalid_argument);
  EXPECT_THROW(WriteFillsCsv(path, {{"A", 3, 2, "spline"}}), std::invalid_argument);
  EXPECT_EQ(ReadFillsCsv(path).size(), 1u);  // untouched
}

TEST(FillsCsv, MalformedFilesNameTheLine) {
  const std::filesystem::path path = testing::TempDir() / "fills.csv";
  WriteText(path, "marker,first_frame,last_frame,method\nA,5,3,spline\n");
  try {
    ReadFillsCsv(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  WriteText(path, "marker,first,last\n");
  EXPECT_THROW(ReadFillsCsv(path), InputError);
}

}  // namespace
}  // namespace hamilton
