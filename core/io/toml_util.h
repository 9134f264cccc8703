#pragma once
// Helpers of the TOML readers and writers in core/io/text_io.h (toml++): parsing with InputErrors
// that name the file and the line, typed access to keys with InputErrors that name the key, and
// printing of keys, strings and numbers (shortest round trip). Internal to core/io.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace hamilton::toml_util {

// Parses `path`; a syntax error becomes InputError(file, "line L, column C", description).
toml::table ParseFile(const std::filesystem::path& path);
toml::table ParseText(std::string_view text, const std::string& file);

// A table of a parsed document with the name used for it in error messages ("[cam_01]",
// "[[segment]] 3"). Getters throw InputError(file, "<name>.key", what (line N)) when the key is
// missing (required getters) or has the wrong type or value.
class Table {
 public:
  Table(const toml::table& table, std::string file, std::string name)
      : table_(table), file_(std::move(file)), name_(std::move(name)) {}

  const toml::table& table() const { return table_; }
  const std::string& file() const { return file_; }
  const std::string& name() const { return name_; }
  std::string Place(std::string_view key) const;
  bool Has(std::string_view key) const { return table_.contains(key); }
  [[noreturn]] void Fail(std::string_view key, const std::string& what) const;

  std::string String(std::string_view key) const;
  std::optional<std::string> OptionalString(std::string_view key) const;
  double Double(std::string_view key) const;  // integer or float, finite
  std::optional<double> OptionalDouble(std::string_view key) const;
  // An integer (or a float with an integral value, as Pose2Sim writes sizes).
  int64_t Int(std::string_view key) const;
  bool Bool(std::string_view key) const;
  std::optional<bool> OptionalBool(std::string_view key) const;
  std::vector<double> Doubles(std::string_view key) const;       // array of finite numbers
  std::vector<int64_t> Ints(std::string_view key) const;         // array of integers
  std::vector<std::string> Strings(std::string_view key) const;  // array of strings
  std::vector<std::vector<double>> DoubleRows(std::string_view key) const;  // array of arrays
  Table SubTable(std::string_view key) const;
  std::optional<Table> OptionalSubTable(std::string_view key) const;

 private:
  const toml::node& Node(std::string_view key) const;
  std::vector<double> NumberArray(const toml::node& node, std::string_view key) const;

  const toml::table& table_;
  std::string file_;
  std::string name_;
};

// The tables of an array of tables `[[key]]` of `root` (absent: none), named "[[key]] N" (from 1)
// in error messages; anything else under `key` is an InputError.
std::vector<Table> TablesOf(const Table& root, std::string_view key);

// Source line of a node (0 when unknown).
inline int LineOf(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

// Printing for writers: a bare key when it is one (A-Za-z0-9_-), else a quoted one; a basic string
// with escapes; a float that reads back exactly and always looks like a float ("1.0", "nan").
std::string Key(std::string_view key);
std::string Quote(std::string_view text);
std::string Float(double value);
std::string FloatArray(const double* values, size_t count);

}  // namespace hamilton::toml_util
