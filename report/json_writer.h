#pragma once
// A small streaming JSON writer for the report's data (the page reads it with JSON.parse), and
// base64 for the large numeric arrays the page decodes into typed arrays. Internal to report/.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hamilton::report {

// Standard base64 (RFC 4648, with padding) of raw bytes.
std::string Base64(std::span<const uint8_t> bytes);
// The bytes of little-endian Float32 values, base64 (x86 and ARM are little-endian; the page reads
// them as a Float32Array).
std::string Base64Floats(std::span<const float> values);

// Builds one JSON text. Keys and values are appended in call order; commas are placed by the
// writer. Non-finite numbers become null (JSON has no NaN).
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  JsonWriter& Number(double value);
  JsonWriter& Int(long long value);
  JsonWriter& Bool(bool value);
  JsonWriter& Null();
  // A JSON text made elsewhere (e.g. `hamilton evaluate --json`), inserted as one value.
  JsonWriter& Raw(std::string_view json);
  // Shorthands for a key and its value.
  JsonWriter& Field(std::string_view key, std::string_view value) { return Key(key).String(value); }
  JsonWriter& Field(std::string_view key, const char* value) { return Key(key).String(value); }
  JsonWriter& Field(std::string_view key, double value) { return Key(key).Number(value); }
  JsonWriter& Field(std::string_view key, int value) { return Key(key).Int(value); }
  JsonWriter& Field(std::string_view key, bool value) { return Key(key).Bool(value); }
  JsonWriter& Strings(std::string_view key, const std::vector<std::string>& values);
  JsonWriter& Ints(std::string_view key, const std::vector<int>& values);

  const std::string& text() const { return text_; }

 private:
  void BeforeValue();
  std::string text_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

// `value` as a JSON string literal, quotes included; '<' is escaped so that the text can sit
// inside an HTML <script> element.
std::string JsonQuote(std::string_view value);

}  // namespace hamilton::report
