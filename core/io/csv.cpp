#include "core/io/csv.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <system_error>

#include "core/error.h"

namespace hamilton::csv {

namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

void AppendDouble(std::string& out, double value) {
  char buffer[32];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

void AppendInt(std::string& out, long long value) {
  char buffer[24];
  const std::to_chars_result result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

std::string FormatDouble(double value) {
  std::string out;
  AppendDouble(out, value);
  return out;
}

bool ParseDouble(std::string_view field, double* value) {
  field = Trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const std::from_chars_result result =
      std::from_chars(field.data(), field.data() + field.size(), *value);
  // from_chars reports ERANGE for subnormal results too; only overflow is an error here.
  if (result.ec == std::errc::result_out_of_range) return false;
  return result.ec == std::errc() && result.ptr == field.data() + field.size();
}

bool ParseInt(std::string_view field, long long* value) {
  field = Trim(field);
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const std::from_chars_result result =
      std::from_chars(field.data(), field.data() + field.size(), *value);
  return result.ec == std::errc() && result.ptr == field.data() + field.size();
}

CsvReader::CsvReader(std::string file, std::string_view text, int lines_before)
    : file_(std::move(file)), text_(text), line_number_(lines_before) {
  if (lines_before == 0 && text_.substr(0, 3) == "\xEF\xBB\xBF") position_ = 3;
}

bool CsvReader::Next() {
  while (position_ < text_.size()) {
    const size_t end = std::min(text_.find('\n', position_), text_.size());
    std::string_view line = text_.substr(position_, end - position_);
    position_ = end + 1;
    ++line_number_;
    if (Trim(line).empty()) continue;
    fields_.clear();
    size_t start = 0;
    while (true) {
      const size_t comma = line.find(',', start);
      if (comma == std::string_view::npos) {
        fields_.push_back(Trim(line.substr(start)));
        break;
      }
      fields_.push_back(Trim(line.substr(start, comma - start)));
      start = comma + 1;
    }
    return true;
  }
  return false;
}

void CsvReader::Fail(const std::string& what) const {
  throw InputError(file_, "line " + std::to_string(line_number_), what);
}

double CsvReader::Double(size_t i, std::string_view column) const {
  double value = 0.0;
  if (!ParseDouble(fields_[i], &value))
    Fail(std::string(column) + " '" + std::string(fields_[i]) + "' is not a number");
  if (!std::isfinite(value))
    Fail(std::string(column) + " must be finite, got '" + std::string(fields_[i]) + "'");
  return value;
}

long long CsvReader::Int(size_t i, std::string_view column, long long min, long long max) const {
  long long value = 0;
  if (!ParseInt(fields_[i], &value))
    Fail(std::string(column) + " '" + std::string(fields_[i]) + "' is not an integer");
  if (value < min || value > max)
    Fail(std::string(column) + " " + std::to_string(value) + " is out of range [" +
         std::to_string(min) + ", " + std::to_string(max) + "]");
  return value;
}

void CsvReader::ExpectFields(size_t count) const {
  if (fields_.size() != count)
    Fail("expected " + std::to_string(count) + " comma-separated fields, got " +
         std::to_string(fields_.size()));
}

size_t CsvReader::ReadHeader(const std::vector<std::string_view>& expected, bool optional_last) {
  std::string wanted;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (i) wanted += ',';
    wanted += expected[i];
  }
  if (!Next())
    throw InputError(file_, "line 1", "the file is empty; expected the header '" + wanted + "'");
  bool ok =
      fields_.size() == expected.size() || (optional_last && fields_.size() + 1 == expected.size());
  for (size_t i = 0; ok && i < fields_.size(); ++i) ok = fields_[i] == expected[i];
  if (!ok) Fail("expected the header '" + wanted + "'");
  return fields_.size();
}

}  // namespace hamilton::csv
