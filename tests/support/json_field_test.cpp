#include <gtest/gtest.h>

#include "support/error.hpp"
#include "support/json.hpp"

using footlab::InputError;
using footlab::support::Json;
using footlab::support::JsonField;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}
}  // namespace

TEST(JsonField, NamesTheFileAndPathOfAMissingField) {
  const Json doc = Json::parse(R"({"transitions": [["q0", "1", "2"]]})");
  const JsonField root(doc, "m.json");
  EXPECT_EQ(error_of([&] { root["states"]; }), "m.json: states: missing required field");
  EXPECT_EQ(error_of([&] { root["transitions"][0][3]; }),
            "m.json: transitions[0]: expected at least 4 elements, found 3");
  EXPECT_EQ(error_of([&] { root["transitions"][0][0].as_int64(); }),
            "m.json: transitions[0][0]: expected a decimal integer, found \"q0\"");
  EXPECT_EQ(error_of([&] { root["transitions"].as_string(); }), "m.json: transitions: expected a string, found array");
}

TEST(JsonField, ReadsBigIntegersFromStringsAndNumbers) {
  const Json doc = Json::parse(R"({"a": "-123456789012345678901234567890", "b": 42, "c": "12x", "d": 1.5})");
  const JsonField root(doc, "f.json");
  EXPECT_EQ(root["a"].as_bigint().get_str(), "-123456789012345678901234567890");
  EXPECT_EQ(root["b"].as_bigint(), 42);
  EXPECT_EQ(error_of([&] { root["c"].as_bigint(); }), "f.json: c: expected a decimal integer, found \"12x\"");
  EXPECT_NE(error_of([&] { root["d"].as_bigint(); }).find("non-integer"), std::string::npos);
  EXPECT_NE(error_of([&] { root["a"].as_int64(); }).find("64 bits"), std::string::npos);
}

TEST(JsonField, ReadsUnsignedIntegersUpTo2To64) {
  const Json doc = Json::parse(
      R"({"seed": 18446744073709551615, "text": "18446744073709551615", "over": "18446744073709551616", "neg": -1})");
  const JsonField root(doc, "p.json");
  EXPECT_EQ(root["seed"].as_uint64(), 18446744073709551615ull);
  EXPECT_EQ(root["text"].as_uint64(), 18446744073709551615ull);
  EXPECT_EQ(error_of([&] { root["over"].as_uint64(); }), "p.json: over: integer does not fit in 64 bits");
  EXPECT_EQ(error_of([&] { root["neg"].as_uint64(); }), "p.json: neg: must not be negative");
}

TEST(JsonField, RejectsUnknownKeys) {
  const Json doc = Json::parse(R"({"start": [0, 0], "gaol": [1, 1]})");
  EXPECT_EQ(error_of([&] { JsonField(doc, "e.json").expect_keys({"start", "goal"}); }), "e.json: gaol: unknown field");
}

TEST(JsonField, MalformedJsonNamesTheOrigin) {
  const std::string message = error_of([] { footlab::support::parse_json("{\"a\": [1, 2", "x.json"); });
  EXPECT_EQ(message.rfind("x.json: malformed JSON", 0), 0u) << message;
}
