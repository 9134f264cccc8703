#pragma once
// Helpers of the CSV readers and writers in core/io/text_io.h: a line splitter that knows its line
// number, locale-independent number parsing (std::from_chars) and shortest round-trip number
// printing (std::to_chars). Internal to core/io.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton::csv {

// The shortest decimal text that reads back to exactly `value` ("nan", "inf", "-inf" when not
// finite).
std::string FormatDouble(double value);
// Appends FormatDouble(value) to `out` without allocating.
void AppendDouble(std::string& out, double value);
void AppendInt(std::string& out, long long value);

// Parses a whole field (surrounding blanks allowed, a leading '+' allowed). False when the field is
// not a number or has trailing characters. Doubles may be NaN or infinite: the caller checks.
bool ParseDouble(std::string_view field, double* value);
bool ParseInt(std::string_view field, long long* value);

// Splits a CSV text (no quoting: Hamilton's CSVs hold numbers and plain names) into lines of
// fields. Blank lines are skipped, "\r\n" line ends and a UTF-8 byte-order mark are accepted.
class CsvReader {
 public:
  // `file` names the file in error messages; `text` must outlive the reader. A text that is a
  // later piece of the file (a streaming read) gives the lines before it, so that errors name the
  // file's line.
  CsvReader(std::string file, std::string_view text, int lines_before = 0);

  // Moves to the next non-blank line; false at the end of the text.
  bool Next();
  int line() const { return line_number_; }  // 1-based line of the current row
  size_t size() const { return fields_.size(); }
  std::string_view field(size_t i) const { return fields_[i]; }
  const std::string& file() const { return file_; }

  // Throws InputError(file, "line N", what).
  [[noreturn]] void Fail(const std::string& what) const;
  // Field `i` as a finite double / an integer in [min, max]; `column` names it in errors.
  double Double(size_t i, std::string_view column) const;
  long long Int(size_t i, std::string_view column, long long min, long long max) const;
  // Fails unless the current row has one of the given field counts.
  void ExpectFields(size_t count) const;
  // Reads the header line and fails unless it equals `expected` (blanks around names ignored).
  // Returns the number of columns of the header; `optional_last` allows the last column to be
  // absent.
  size_t ReadHeader(const std::vector<std::string_view>& expected, bool optional_last = false);

 private:
  std::string file_;
  std::string_view text_;
  size_t position_ = 0;
  int line_number_ = 0;
  std::vector<std::string_view> fields_;
};

}  // namespace hamilton::csv
