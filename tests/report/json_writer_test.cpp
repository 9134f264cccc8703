#include "report/json_writer.h"

#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

namespace hamilton::report {
namespace {

std::string Base64Of(const std::string& text) {
  return Base64({reinterpret_cast<const uint8_t*>(text.data()), text.size()});
}

TEST(Base64, MatchesTheRfc4648Vectors) {
  EXPECT_EQ(Base64Of(""), "");
  EXPECT_EQ(Base64Of("f"), "Zg==");
  EXPECT_EQ(Base64Of("fo"), "Zm8=");
  EXPECT_EQ(Base64Of("foo"), "Zm9v");
  EXPECT_EQ(Base64Of("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64Of("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64Of("foobar"), "Zm9vYmFy");
}

TEST(Base64, FloatsAreLittleEndianFloat32) {
  const std::vector<float> values = {1.0f};  // 0x3f800000 -> bytes 00 00 80 3f
  EXPECT_EQ(Base64Floats(values), "AACAPw==");
}

TEST(JsonWriter, PlacesCommasAndNestsContainers) {
  JsonWriter json;
  json.BeginObject().Field("a", 1).Key("b").BeginArray().Int(1).String("x").Null().EndArray();
  json.Field("c", true).Key("d").BeginObject().EndObject().Strings("e", {"p", "q"}).EndObject();
  EXPECT_EQ(json.text(), R"({"a":1,"b":[1,"x",null],"c":true,"d":{},"e":["p","q"]})");
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
  JsonWriter json;
  json.BeginArray().Number(std::numeric_limits<double>::quiet_NaN()).Number(0.5).EndArray();
  EXPECT_EQ(json.text(), "[null,0.5]");
}

TEST(JsonQuote, EscapesQuotesControlsAndScriptEnds) {
  EXPECT_EQ(JsonQuote("a\"b\\c\n"), R"("a\"b\\c\n")");
  EXPECT_EQ(JsonQuote(std::string("\x01", 1)), R"("\u0001")");
  EXPECT_EQ(JsonQuote("</script>"), R"("\u003c/script>")");
}

TEST(JsonWriter, RawJsonCannotCloseTheScriptElement) {
  JsonWriter json;
  json.BeginObject().Key("figures").Raw(R"({"name":"</script>"})").EndObject();
  EXPECT_EQ(json.text().find("</"), std::string::npos);
  EXPECT_NE(json.text().find(R"(\u003c/script>)"), std::string::npos);
}

}  // namespace
}  // namespace hamilton::report
