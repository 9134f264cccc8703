#pragma once
// The lines of a text file as views into it: LF or CRLF line ends, a UTF-8 byte-order mark skipped.
// Shared by the line-oriented readers (TRC, BVH); the views live as long as the text.

#include <string_view>
#include <vector>

namespace hamilton {

inline std::vector<std::string_view> SplitLines(std::string_view text) {
  std::vector<std::string_view> lines;
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

}  // namespace hamilton
