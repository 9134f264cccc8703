#pragma once
// Numbers as the report's tables and notes print them.

#include <cstdio>
#include <string>

namespace hamilton::report {

// `value` through a printf format with one double conversion, e.g. Format("%.2f", fx).
inline std::string Format(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), format, value);
  return text;
}

}  // namespace hamilton::report
