#include "core/io/csv_blocks.h"

#include <algorithm>

#include "core/error.h"

namespace hamilton::csv {

CsvBlockReader::CsvBlockReader(const std::filesystem::path& path, size_t block_bytes)
    : file_(path.string()),
      in_(path, std::ios::binary),
      block_bytes_(std::max<size_t>(1, block_bytes)) {
  CheckInput(in_.good(), file_, "", "cannot open the file");
}

bool CsvBlockReader::ReadBlock() {
  text_.swap(partial_);
  partial_.clear();
  while (in_) {
    const size_t old = text_.size();
    text_.resize(old + block_bytes_);
    in_.read(text_.data() + old, static_cast<std::streamsize>(block_bytes_));
    text_.resize(old + static_cast<size_t>(in_.gcount()));
    const size_t last = text_.rfind('\n');
    if (last != std::string::npos) {
      partial_.assign(text_, last + 1, std::string::npos);
      text_.resize(last + 1);
      return true;
    }
  }
  return !text_.empty();  // the last line, without a line end
}

bool CsvBlockReader::Next() {
  while (true) {
    if (reader_ && reader_->Next()) return true;
    if (reader_) lines_before_ += static_cast<int>(std::count(text_.begin(), text_.end(), '\n'));
    if (!ReadBlock()) return false;
    reader_ = std::make_unique<CsvReader>(file_, text_, lines_before_);
  }
}

}  // namespace hamilton::csv
