// The JSON reader the Foxglove server will read its clients' messages with:
// every value kind, the escapes, typed reads that name the path, and hostile
// input refused with the byte where it went wrong, never read past its end.
#include <catch2/catch.hpp>

#include <random>

#include "alphanav/json/json_value.hpp"

using namespace alphanav::json;

TEST_CASE("parse_json reads every kind of value, in document order") {
  const JsonValue v = parse_json(
      R"( {"op": "subscribe", "subscriptions": [{"id": 1, "channelId": 4294967295}, {"id": 2, "channelId": 7}],
          "f": -1.5e2, "t": true, "n": null, "e": [], "o": {}} )");
  const auto& o = v.as_object();
  REQUIRE(o.size() == 7);
  CHECK(o[0].first == "op");
  CHECK(v.at("op").as_string() == "subscribe");
  const auto& subs = v.at("subscriptions").as_array();
  REQUIRE(subs.size() == 2);
  CHECK(subs[0].at("channelId").as_integer(0, 4294967295) == 4294967295);
  CHECK(subs[1].at("id").as_integer(0, 10) == 2);
  CHECK(v.at("f").as_number() == -150.0);
  CHECK(v.at("t").as_bool());
  CHECK(v.at("n").is_null());
  CHECK(v.at("e").as_array().empty());
  CHECK(v.at("o").as_object().empty());
  CHECK(v.find("missing") == nullptr);
}

TEST_CASE("strings: every escape, and u-escapes with surrogate pairs, to UTF-8") {
  CHECK(parse_json(R"("a\"b\\c\/d\b\f\n\r\t")").as_string() == "a\"b\\c/d\b\f\n\r\t");
  CHECK(parse_json(R"("\u00e9\u20ac")").as_string() == "\xc3\xa9\xe2\x82\xac");
  CHECK(parse_json(R"("\ud83d\ude00")").as_string() == "\xf0\x9f\x98\x80");
  CHECK(parse_json("\"\xc3\xa9\"").as_string() == "\xc3\xa9");  // UTF-8 passes through
}

TEST_CASE("typed reads name the path and what it was") {
  const JsonValue v = parse_json(R"({"id": 1.5, "name": 3, "list": {}})");
  CHECK_THROWS_WITH(v.at("id").as_integer(0, 10, "subscriptions[2].id"),
                    Catch::Contains("subscriptions[2].id must be an integer from 0 to 10"));
  CHECK_THROWS_WITH(v.at("name").as_string("name"), Catch::Contains("name must be a string, not a number"));
  CHECK_THROWS_WITH(v.at("list").as_array("list"), Catch::Contains("must be an array, not an object"));
  CHECK_THROWS_WITH(v.at("nope", "message"), Catch::Contains("message has no member 'nope'"));
  CHECK_THROWS_WITH(parse_json("[1]").at("x", "message"), Catch::Contains("message must be an object, not an array"));
  CHECK_THROWS_WITH(parse_json("-5").as_integer(0, 10), Catch::Contains("from 0 to 10"));
}

TEST_CASE("malformed documents are refused at the byte where they go wrong") {
  const std::pair<const char*, const char*> bad[] = {
      {"", "at byte 0: expected a value"},
      {"{\"a\" 1}", "at byte 5: expected ':'"},
      {"{\"a\": 1,}", "at byte 8: expected a string key"},
      {"[1 2]", "at byte 3: expected ',' or ']'"},
      {"{\"a\": 1 \"b\": 2}", "at byte 8: expected ',' or '}'"},
      {"\"open", "a string is not closed"},
      {"\"a\x01\"", "at byte 2: a control character"},
      {"\"\\x\"", "an unknown escape"},
      {"\"\\u12g4\"", "expected a hex digit"},
      {"\"\\ud83d\"", "the low half of a surrogate pair"},
      {"\"\\ude00\"", "a lone low surrogate"},
      {"01", "at byte 1: expected the end"},
      {"1.", "expected a digit after '.'"},
      {"1e", "expected a digit in the exponent"},
      {"-", "at byte 0: expected a value"},
      {"1e400", "a number out of range"},
      {"tru", "expected 'true'"},
      {"nul", "expected 'null'"},
      {"{} {}", "at byte 3: expected the end"},
      {"{\"k\": 1, \"k\": 2}", "the key 'k' appears twice"},
      {"NaN", "expected a value"},
  };
  for (const auto& [text, why] : bad) {
    INFO(text);
    CHECK_THROWS_WITH(parse_json(text), Catch::Contains(why));
  }
}

TEST_CASE("limits: depth and size are refused before they cost") {
  std::string deep(100, '[');
  deep += std::string(100, ']');
  CHECK_THROWS_WITH(parse_json(deep), Catch::Contains("nested deeper than 64"));
  CHECK_NOTHROW(parse_json(deep, {1u << 20, 100}));
  CHECK_THROWS_WITH(parse_json(std::string(2000, ' '), {1000, 64}), Catch::Contains("more than 1000"));
}

TEST_CASE("every prefix and random bytes of a document: a value or a JsonError, nothing else") {
  const std::string doc = R"({"op":"advertise","channels":[{"id":1,"topic":"/goal_pose","encoding":"cdr",)"
                          R"("schemaName":"geometry_msgs/msg/PoseStamped","x":[1.5e-3,-2,true,null,"\u00e9"]}]})";
  REQUIRE_NOTHROW(parse_json(doc));
  for (std::size_t n = 0; n < doc.size(); ++n) CHECK_THROWS_AS(parse_json(doc.substr(0, n)), JsonError);
  std::mt19937 rng(7);
  for (int round = 0; round < 2000; ++round) {
    std::string mutated = doc;
    for (int k = 0; k < 3; ++k) mutated[rng() % mutated.size()] = static_cast<char>(rng() % 256);
    try {
      parse_json(mutated);
    } catch (const JsonError&) {
    }
  }
}
