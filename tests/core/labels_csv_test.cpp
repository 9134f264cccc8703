#include "core/io/labels_csv.h"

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

TEST(LabelsCsv, RoundTripWithAndWithoutFlags) {
  const std::filesystem::path path = testing::TempDir() / "labels.csv";
  const std::vector<LabelRecord> labels = {
      {"LASI", 0, 479, 0.975, {}},
      {"RKNE", 100, 180, 0.5, {kSwapRepairedFlag}},
      {"LFHD", 3, 3, 0.0, {kSwapRepairedFlag, kUnverifiedFlag}}};
  WriteLabelsCsv(path, labels);
  std::ifstream in(path);
  std::string header, first;
  std::getline(in, header);
  std::getline(in, first);
  EXPECT_EQ(header, "marker,first_frame,last_frame,confidence,flags");
  EXPECT_EQ(first, "LASI,0,479,0.975,");
  const std::vector<LabelRecord> back = ReadLabelsCsv(path);
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[1].marker, "RKNE");
  EXPECT_EQ(back[1].first_frame, 100);
  EXPECT_EQ(back[1].last_frame, 180);
  EXPECT_DOUBLE_EQ(back[1].confidence, 0.5);
  EXPECT_TRUE(back[1].HasFlag(kSwapRepairedFlag));
  EXPECT_FALSE(back[0].HasFlag(kSwapRepairedFlag));
  EXPECT_TRUE(back[0].flags.empty());
  EXPECT_EQ(back[2].flags, (std::vector<std::string>{kSwapRepairedFlag, kUnverifiedFlag}));
  WriteLabelsCsv(path, {});
  EXPECT_TRUE(ReadLabelsCsv(path).empty());
}

TEST(LabelsCsv, BadRecordsLeaveTheOldFile) {
  const std::filesystem::path path = testing::TempDir() / "labels.csv";
  WriteLabelsCsv(path, {{"A", 1, 2, 0.9, {}}});
  EXPECT_THROW(WriteLabelsCsv(path, {{"A,B", 1, 2, 0.9, {}}}), std::invalid_argument);
  EXPECT_THROW(WriteLabelsCsv(path, {{"A", 3, 2, 0.9, {}}}), std::invalid_argument);
  EXPECT_THROW(WriteLabelsCsv(path, {{"A", 1, 2, 1.5, {}}}), std::invalid_argument);
  EXPECT_THROW(WriteLabelsCsv(path, {{"A", 1, 2, 0.5, {"a;b"}}}), std::invalid_argument);
  ASSERT_EQ(ReadLabelsCsv(path).size(), 1u);
}

TEST(LabelsCsv, MalformedFilesNameTheLine) {
  const std::filesystem::path path = testing::TempDir() / "labels.csv";
  WriteText(path, "marker,first_frame,last_frame,confidence,flags\nA,1,2,0.5,\nB,5,4,0.5,\n");
  try {
    ReadLabelsCsv(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  WriteText(path, "marker,first_frame,last_frame,confidence,flags\nA,1,2,1.2,\n");
  EXPECT_THROW(ReadLabelsCsv(path), InputError);
  WriteText(path, "marker,first,last,confidence,flags\n");
  EXPECT_THROW(ReadLabelsCsv(path), InputError);
  WriteText(path, "marker,first_frame,last_frame,confidence,flags\nA,1,2,0.5\n");
  EXPECT_THROW(ReadLabelsCsv(path), InputError);
}

}  // namespace
}  // namespace hamilton
