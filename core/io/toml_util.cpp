#include "core/io/toml_util.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/error.h"
#include "core/io/atomic_file.h"
#include "core/io/csv.h"

namespace hamilton::toml_util {

toml::table ParseText(std::string_view text, const std::string& file) {
  try {
    return toml::parse(text, std::string_view(file));
  } catch (const toml::parse_error& error) {
    const toml::source_region& where = error.source();
    throw InputError(file,
                     "line " + std::to_string(where.begin.line) + ", column " +
                         std::to_string(where.begin.column),
                     "not valid TOML: " + std::string(error.description()));
  }
}

toml::table ParseFile(const std::filesystem::path& path) {
  return ParseText(ReadFileToString(path), path.string());
}

std::vector<Table> TablesOf(const Table& root, std::string_view key) {
  std::vector<Table> tables;
  if (!root.Has(key)) return tables;
  const toml::array* array = root.table().get(key)->as_array();
  if (!array) root.Fail(key, "expected an array of tables [[" + std::string(key) + "]]");
  for (size_t i = 0; i < array->size(); ++i) {
    const toml::table* table = (*array)[i].as_table();
    if (!table) root.Fail(key, "expected an array of tables [[" + std::string(key) + "]]");
    tables.emplace_back(*table, root.file(),
                        "[[" + std::string(key) + "]] " + std::to_string(i + 1));
  }
  return tables;
}

std::string Table::Place(std::string_view key) const {
  return name_.empty() ? std::string(key) : name_ + "." + std::string(key);
}

void Table::Fail(std::string_view key, const std::string& what) const {
  std::string message = what;
  if (const toml::node* node = table_.get(key); node && LineOf(*node) > 0)
    message += " (line " + std::to_string(LineOf(*node)) + ")";
  else if (LineOf(table_) > 0)
    message += " (table at line " + std::to_string(LineOf(table_)) + ")";
  throw InputError(file_, Place(key), message);
}

const toml::node& Table::Node(std::string_view key) const {
  const toml::node* node = table_.get(key);
  if (!node) Fail(key, "missing key");
  return *node;
}

std::string Table::String(std::string_view key) const {
  const toml::node& node = Node(key);
  if (!node.is_string()) Fail(key, "expected a string");
  return *node.value<std::string>();
}

std::optional<std::string> Table::OptionalString(std::string_view key) const {
  if (!Has(key)) return std::nullopt;
  return String(key);
}

namespace {

// A finite number from an integer or float node, or nullopt.
std::optional<double> NumberOf(const toml::node& node) {
  if (node.is_integer()) return static_cast<double>(*node.value<int64_t>());
  if (node.is_floating_point()) return *node.value<double>();
  return std::nullopt;
}

}  // namespace

double Table::Double(std::string_view key) const {
  const std::optional<double> value = NumberOf(Node(key));
  if (!value) Fail(key, "expected a number");
  if (!std::isfinite(*value)) Fail(key, "must be finite");
  return *value;
}

std::optional<double> Table::OptionalDouble(std::string_view key) const {
  if (!Has(key)) return std::nullopt;
  return Double(key);
}

int64_t Table::Int(std::string_view key) const {
  const toml::node& node = Node(key);
  if (node.is_integer()) return *node.value<int64_t>();
  if (node.is_floating_point()) {
    const double v = *node.value<double>();
    if (std::isfinite(v) && v == std::round(v) && std::abs(v) < 9e15)
      return static_cast<int64_t>(v);
  }
  Fail(key, "expected an integer");
}

bool Table::Bool(std::string_view key) const {
  const toml::node& node = Node(key);
  if (!node.is_boolean()) Fail(key, "expected true or false");
  return *node.value<bool>();
}

std::optional<bool> Table::OptionalBool(std::string_view key) const {
  if (!Has(key)) return std::nullopt;
  return Bool(key);
}

std::vector<double> Table::NumberArray(const toml::node& node, std::string_view key) const {
  const toml::array* array = node.as_array();
  if (!array) Fail(key, "expected an array of numbers");
  std::vector<double> values;
  values.reserve(array->size());
  for (const toml::node& element : *array) {
    const std::optional<double> value = NumberOf(element);
    if (!value) Fail(key, "expected an array of numbers");
    if (!std::isfinite(*value)) Fail(key, "numbers must be finite");
    values.push_back(*value);
  }
  return values;
}

std::vector<double> Table::Doubles(std::string_view key) const {
  return NumberArray(Node(key), key);
}

std::vector<int64_t> Table::Ints(std::string_view key) const {
  const std::vector<double> values = Doubles(key);
  std::vector<int64_t> ints;
  for (double v : values) {
    if (v != std::round(v) || std::abs(v) > 9e15) Fail(key, "expected an array of integers");
    ints.push_back(static_cast<int64_t>(v));
  }
  return ints;
}

std::vector<std::string> Table::Strings(std::string_view key) const {
  const toml::array* array = Node(key).as_array();
  if (!array) Fail(key, "expected an array of strings");
  std::vector<std::string> values;
  for (const toml::node& element : *array) {
    if (!element.is_string()) Fail(key, "expected an array of strings");
    values.push_back(*element.value<std::string>());
  }
  return values;
}

std::vector<std::vector<double>> Table::DoubleRows(std::string_view key) const {
  const toml::array* array = Node(key).as_array();
  if (!array) Fail(key, "expected an array of arrays of numbers");
  std::vector<std::vector<double>> rows;
  for (const toml::node& element : *array) rows.push_back(NumberArray(element, key));
  return rows;
}

Table Table::SubTable(std::string_view key) const {
  const toml::table* table = Node(key).as_table();
  if (!table) Fail(key, "expected a table");
  std::string name = "[";
  name.append(key).append("]");
  return Table(*table, file_, name);
}

std::optional<Table> Table::OptionalSubTable(std::string_view key) const {
  if (!Has(key)) return std::nullopt;
  return SubTable(key);
}

std::string Key(std::string_view key) {
  bool bare = !key.empty();
  for (char c : key)
    bare = bare && ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-');
  return bare ? std::string(key) : Quote(key);
}

std::string Quote(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04X", c);
          out += buffer;
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  return out + "\"";
}

std::string Float(double value) {
  std::string text = csv::FormatDouble(value);
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";  // "n": nan, inf
  return text;
}

std::string FloatArray(const double* values, size_t count) {
  std::string out = "[";
  for (size_t i = 0; i < count; ++i) out += (i ? ", " : "") + Float(values[i]);
  return out + "]";
}

}  // namespace hamilton::toml_util
