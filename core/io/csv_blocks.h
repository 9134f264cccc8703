#pragma once
// A CSV file read a block of whole lines at a time (about 1 MB), for readers whose memory must
// not grow with the file (docs/streaming.md): the rows, one after the other, are those a
// csv::CsvReader over the whole text gives, and errors name the file's line.

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "core/io/csv.h"

namespace hamilton::csv {

class CsvBlockReader {
 public:
  // Throws InputError naming the file when it cannot be opened. `block_bytes` (>= 1) is the size
  // of a read; a line longer than that is read whole.
  explicit CsvBlockReader(const std::filesystem::path& path, size_t block_bytes = 1 << 20);

  // Moves to the next non-blank row; false at the end of the file.
  bool Next();
  // The current row (valid after Next() returned true, until the next call).
  const CsvReader& row() const { return *reader_; }
  const std::string& file() const { return file_; }

 private:
  bool ReadBlock();  // the next block of whole lines into text_; false at the end of the file

  std::string file_;
  std::ifstream in_;
  size_t block_bytes_;
  std::string text_;     // whole lines, read by reader_
  std::string partial_;  // the start of a line the last read cut
  int lines_before_ = 0;
  std::unique_ptr<CsvReader> reader_;
};

}  // namespace hamilton::csv
