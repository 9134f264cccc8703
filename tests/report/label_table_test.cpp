#include "report/label_table.h"

#include <gtest/gtest.h>

namespace hamilton::report {
namespace {

std::vector<LabelRecord> Labels() {
  return {{"LASI", 0, 239, 0.97, {}},
          {"LFIN", 0, 119, 0.0, {kUnverifiedFlag}},
          {"RKNE", 0, 99, 0.31, {}},
          {"RKNE", 100, 239, 0.95, {kSwapRepairedFlag}}};
}

TEST(LabelTable, LeastConfidentFirstThenUnverified) {
  const Table t = LabelTable(Labels(), 240.0);
  ASSERT_EQ(t.rows.size(), 4u);
  ASSERT_EQ(t.columns.size(), 5u);
  EXPECT_EQ(t.rows[0], (std::vector<std::string>{"RKNE", "0-99", "0.42", "0.310", ""}));
  EXPECT_EQ(t.rows[1][0], "RKNE");
  EXPECT_EQ(t.rows[1][4], "swap_repaired");
  EXPECT_EQ(t.rows[2][0], "LASI");
  EXPECT_EQ(t.rows[3], (std::vector<std::string>{"LFIN", "0-119", "0.50", "-", "unverified"}));
}

TEST(LabelTable, NoteCountsDoubtfulUnverifiedAndRepaired) {
  EXPECT_EQ(LabelNote(Labels()),
            "4 labelled stretches of 3 markers; 1 below 0.5 confidence; 1 unverified (no marker "
            "of their segment in view); 1 swaps repaired.");
  EXPECT_EQ(LabelNote({}),
            "0 labelled stretches of 0 markers; 0 below 0.5 confidence; 0 unverified (no marker "
            "of their segment in view); 0 swaps repaired.");
}

}  // namespace
}  // namespace hamilton::report
