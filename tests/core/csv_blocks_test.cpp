// CsvBlockReader: a file read in blocks of any size gives the rows and line numbers that a
// CsvReader over the whole text gives.
#include "core/io/csv_blocks.h"

#include <random>

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/core/text_io_test_util.h"
#include "tests/testing.h"

namespace hamilton::csv {
namespace {

struct Row {
  int line;
  std::vector<std::string> fields;
  bool operator==(const Row&) const = default;
};

std::vector<Row> Rows(CsvReader& reader) {
  std::vector<Row> rows;
  while (reader.Next()) {
    Row row{reader.line(), {}};
    for (size_t i = 0; i < reader.size(); ++i) row.fields.emplace_back(reader.field(i));
    rows.push_back(row);
  }
  return rows;
}

// Lines of random fields, blank lines, CRLF ends, a byte-order mark, maybe no final line end.
std::string RandomCsv(std::mt19937& rng) {
  std::uniform_int_distribution<int> lines(0, 60), fields(1, 6), kind(0, 9), digit(0, 9);
  std::string text = kind(rng) < 3 ? "\xEF\xBB\xBF" : "";
  for (int l = lines(rng); l > 0; --l) {
    if (kind(rng) == 0) {
      text += kind(rng) < 5 ? "\n" : "  \r\n";
      continue;
    }
    for (int f = fields(rng); f > 0; --f) {
      for (int d = digit(rng); d > 0; --d) text += static_cast<char>('0' + digit(rng));
      if (f > 1) text += ',';
    }
    text += kind(rng) < 2 ? "\r\n" : "\n";
  }
  if (!text.empty() && kind(rng) < 3) text += "7,8";
  return text;
}

TEST(CsvBlockReader, BlocksOfAnySizeGiveTheWholeTextsRows) {
  std::mt19937 rng(4);
  const auto path = testing::TempDir() / "rows.csv";
  for (int trial = 0; trial < 100; ++trial) {
    const std::string text = RandomCsv(rng);
    testing::WriteText(path, text);
    CsvReader whole(path.string(), text);
    const std::vector<Row> expected = Rows(whole);
    for (size_t block : {1, 2, 7, 64, 1 << 20}) {
      CsvBlockReader blocks(path, block);
      std::vector<Row> rows;
      while (blocks.Next()) {
        Row row{blocks.row().line(), {}};
        for (size_t i = 0; i < blocks.row().size(); ++i)
          row.fields.emplace_back(blocks.row().field(i));
        rows.push_back(row);
      }
      ASSERT_TRUE(rows == expected) << "trial " << trial << ", blocks of " << block;
    }
  }
}

TEST(CsvBlockReader, NamesAFileItCannotOpen) {
  EXPECT_THROW(CsvBlockReader(testing::TempDir() / "absent.csv"), InputError);
}

}  // namespace
}  // namespace hamilton::csv
