// The one-pass reader of plain JSON (plain_json.hpp): what it accepts is read as nlohmann's
// strict parse reads it, types and first-pass events included; what it declines is left to the
// strict passes, so parse_json's answers and messages are those of before.
#include "regrasp/io/plain_json.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>
#include <vector>

#include "regrasp/io/json_input.hpp"
#include "regrasp/model/input_error.hpp"
#include "same_json.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

using test::same_json;

// The events of a first pass, written down (a float's text is not: the reader gives none).
class EventLog : public ShapePass {
 public:
  void restart() override { events.clear(); }
  bool null() override { return log("null"); }
  bool boolean(bool b) override { return log(b ? "true" : "false"); }
  bool number_integer(json::number_integer_t v) override { return log("int " + std::to_string(v)); }
  bool number_unsigned(json::number_unsigned_t v) override { return log("unsigned " + std::to_string(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) override { return log("float " + json(v).dump()); }
  bool string(json::string_t& s) override { return log("string " + s); }
  bool binary(json::binary_t&) override { return log("binary"); }
  bool start_object(std::size_t) override { return log("{"); }
  bool key(json::string_t& k) override { return log("key " + k); }
  bool end_object() override { return log("}"); }
  bool start_array(std::size_t) override { return log("["); }
  bool end_array() override { return log("]"); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
  std::vector<std::string> events;

 private:
  bool log(std::string e) {
    events.push_back(std::move(e));
    return true;
  }
};

// What the reader accepts, nlohmann's strict parse reads the same, with the same events.
void expect_as_nlohmann_reads(const std::string& text) {
  EventLog plain_events, strict_events;
  const std::optional<json> plain = read_plain_json(text, &plain_events);
  if (!plain) return;
  const json strict = json::parse(text);
  EXPECT_TRUE(same_json(*plain, strict)) << text;
  (void)json::sax_parse(text, &strict_events);
  EXPECT_EQ(plain_events.events, strict_events.events) << text;
}

TEST(PlainJson, ReadsAQueryWithNlohmannsTypes) {
  const std::string text = R"( {"id":"7","n":3,"m":-2,"z":-0,"x":0.25,"e":1e2,"b":[true,false,null],"o":{}} )";
  const std::optional<json> v = read_plain_json(text);
  ASSERT_TRUE(v);
  EXPECT_TRUE((*v)["n"].is_number_unsigned());
  EXPECT_TRUE((*v)["m"].is_number_integer() && !(*v)["m"].is_number_unsigned());
  EXPECT_TRUE((*v)["z"].is_number_integer() && !(*v)["z"].is_number_unsigned());
  EXPECT_TRUE((*v)["x"].is_number_float());
  EXPECT_EQ((*v)["x"].get<double>(), 0.25);
  EXPECT_TRUE((*v)["e"].is_number_float());
  EXPECT_EQ((*v)["e"].get<double>(), 100.0);
  EXPECT_EQ((*v)["b"].dump(), "[true,false,null]");
  expect_as_nlohmann_reads(text);
}

TEST(PlainJson, ReadsEveryDoubleAsStrtodDoes) {
  // Halfway and near-halfway decimal cases, the smallest normal and the largest finite.
  for (const char* number : {"0.1", "2.2250738585072014e-308", "1.7976931348623157e308", "9007199254740993",
                             "9007199254740993.0", "0.30000000000000004", "123456789012345678", "-1e-5", "5e-324"}) {
    const std::string text = std::string("[") + number + "]";
    const std::optional<json> v = read_plain_json(text);
    ASSERT_TRUE(v) << number;
    EXPECT_TRUE(same_json(*v, json::parse(text))) << number;
  }
}

TEST(PlainJson, DeclinesWhatOnlyTheStrictPassesMayName) {
  const std::string deep = std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']');
  for (const std::string& text : {std::string(""),
                                  std::string(" "),
                                  std::string("{\"a\":1,\"a\":2}"),
                                  std::string("\"a\\nb\""),
                                  std::string("\"\xc3\xa9\""),
                                  std::string("\"\x01\""),
                                  std::string("[1,]"),
                                  std::string("{\"a\":1,}"),
                                  std::string("01"),
                                  std::string("1."),
                                  std::string(".5"),
                                  std::string("+1"),
                                  std::string("1e"),
                                  std::string("-"),
                                  std::string("1e400"),
                                  std::string("1234567890123456789"),
                                  std::string("[1] x"),
                                  std::string("[1]\0", 4),
                                  std::string("\xef\xbb\xbf[1]"),
                                  std::string("/*c*/1"),
                                  std::string("tru"),
                                  std::string("nul"),
                                  std::string("{\"a\" 1}"),
                                  std::string("[1 2]"),
                                  std::string("{1:2}"),
                                  deep})
    EXPECT_FALSE(read_plain_json(text)) << text;
  const std::string deepest = std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']');
  EXPECT_TRUE(read_plain_json(deepest));
}

// A first pass that refuses arrays of more than two entries, as the query shape refuses long ones.
class ShortArrays : public ShapePass {
 public:
  void restart() override { counts.clear(); }
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(json::number_integer_t) override { return value(); }
  bool number_unsigned(json::number_unsigned_t) override { return value(); }
  bool number_float(json::number_float_t, const json::string_t&) override { return value(); }
  bool string(json::string_t&) override { return value(); }
  bool binary(json::binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return value() && (counts.push_back(-1), true); }
  bool key(json::string_t&) override { return true; }
  bool end_object() override { return counts.pop_back(), true; }
  bool start_array(std::size_t) override { return value() && (counts.push_back(0), true); }
  bool end_array() override { return counts.pop_back(), true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }
  std::vector<int> counts;

 private:
  bool value() {
    if (!counts.empty() && counts.back() >= 0 && ++counts.back() > 2) throw InputError("fuzz: a long array");
    return true;
  }
};

TEST(PlainJson, AFirstPassThatRefusesMakesTheTextDeclinedAndParseJsonNamesItAfresh) {
  ShortArrays pass;
  EXPECT_TRUE(read_plain_json("[[1,2],{\"a\":[3]}]", &pass));
  EXPECT_FALSE(read_plain_json("[[1,2,3]]", &pass));
  // parse_json restarts the pass for its strict reading: the refusal is named, not a stale count.
  try {
    (void)parse_json("[[1,2,3]]", "fuzz", &pass);
    ADD_FAILURE() << "a long array was read";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "fuzz: a long array");
  }
  EXPECT_EQ(parse_json("[1,[2]]", "fuzz", &pass).dump(), "[1,[2]]");
}

// Texts near JSON: a random value's text, then a few bytes changed, dropped or doubled.
rc::Gen<std::string> near_json() {
  const auto scalar = rc::gen::oneOf(
      rc::gen::element<std::string>("0", "-0", "1", "-7", "0.5", "-2.5e-3", "1E5", "true", "false", "null", "\"\"",
                                    "\"ab\"", "\"a b\"", "18446744073709551615", "1e308", "4.9e-324"),
      rc::gen::map(rc::gen::arbitrary<double>(), [](double d) { return json(d).dump(); }),
      rc::gen::map(rc::gen::arbitrary<std::int64_t>(), [](std::int64_t i) { return std::to_string(i); }));
  return rc::gen::exec([scalar] {
    const int parts = *rc::gen::inRange(1, 8);
    std::string text = *rc::gen::element<std::string>("[", "{");
    const bool object = text == "{";
    for (int k = 0; k < parts; ++k) {
      if (k) text += ',';
      if (object) text.append(1, '"').append(1, static_cast<char>('a' + *rc::gen::inRange(0, 4))).append("\":");
      text += *rc::gen::oneOf(scalar, rc::gen::just(std::string("[1,{\"k\":[]}]")));
    }
    text += object ? "}" : "]";
    const int edits = *rc::gen::inRange(0, 3);
    for (int e = 0; e < edits && !text.empty(); ++e) {
      const std::size_t at = *rc::gen::inRange<std::size_t>(0, text.size());
      const char c = *rc::gen::element(' ', ',', ':', '"', '[', ']', '{', '}', '-', '.', 'e', '0', '9', '\\', '\0');
      switch (*rc::gen::inRange(0, 3)) {
        case 0:
          text[at] = c;
          break;
        case 1:
          text.erase(at, 1);
          break;
        default:
          text.insert(at, 1, c);
      }
    }
    return text;
  });
}

RC_GTEST_PROP(PlainJson, WhatItAcceptsNlohmannReadsTheSame, ()) {
  const std::string text = *near_json();
  EventLog plain_events, strict_events;
  const std::optional<json> plain = read_plain_json(text, &plain_events);
  RC_CLASSIFY(plain.has_value());
  if (!plain) return;
  json strict;
  RC_ASSERT_FALSE(text.find('\0') != std::string::npos);
  try {
    strict = json::parse(text);
  } catch (const json::exception& e) {
    RC_FAIL(std::string("accepted a text nlohmann refuses: ") + e.what());
  }
  RC_ASSERT(same_json(*plain, strict));
  (void)json::sax_parse(text, &strict_events);
  RC_ASSERT(plain_events.events == strict_events.events);
}

// A text read into the value another text left (its storage reused) reads as it reads afresh:
// accepted or declined alike, the same value and the same first-pass events.
RC_GTEST_PROP(PlainJson, ReadIntoAValueOfAnotherTextItReadsAsAfresh, ()) {
  const std::string before = *near_json(), text = *near_json();
  json reused;
  (void)read_plain_json_into(before, reused);
  EventLog fresh_events, reused_events;
  const std::optional<json> fresh = read_plain_json(text, &fresh_events);
  const bool accepted = read_plain_json_into(text, reused, &reused_events);
  RC_CLASSIFY(accepted);
  RC_ASSERT(accepted == fresh.has_value());
  if (!accepted) return;
  RC_ASSERT(same_json(reused, *fresh));
  RC_ASSERT(reused_events.events == fresh_events.events);
}

TEST(PlainJson, AReusedValueKeepsNothingOfTheLineBefore) {
  // The same keys in another order, fewer entries, other types, a key dropped, one added.
  json v;
  ASSERT_TRUE(read_plain_json_into(R"({"a":[1,2,3],"b":{"x":"long string beyond sso","y":2},"c":"t"})", v));
  ASSERT_TRUE(read_plain_json_into(R"({"c":[0.5],"b":{"y":"s"},"a":[4],"d":null})", v));
  EXPECT_TRUE(same_json(v, json::parse(R"({"a":[4],"b":{"y":"s"},"c":[0.5],"d":null})")));
  // A key twice is declined here as afresh, even where the value before held it once.
  EXPECT_FALSE(read_plain_json_into(R"({"a":1,"b":2,"a":3})", v));
  EXPECT_TRUE(read_plain_json_into(R"([true,{"k":1}])", v));
  EXPECT_TRUE(same_json(v, json::parse(R"([true,{"k":1}])")));
}

}  // namespace
}  // namespace regrasp
