// The writers of json_sink.hpp: whatever order an object's fields come in, JsonText writes the
// text nlohmann's dump writes of the value, and JsonValueSink builds the value itself; a key twice
// or an unbalanced value is a logic error, never a wrong answer.
#include "regrasp/io/json_sink.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "same_json.hpp"

namespace regrasp {
namespace {

using nlohmann::json;
using test::same_json;

std::string dumped(const json& v) { return v.dump(-1, ' ', false, json::error_handler_t::replace); }

// `v` written into `out` token by token, each object's fields in the order `order` gives them
// (a permutation of its keys), a subtree now and then as a whole value.
void emit(const json& v, JsonSink& out, const std::function<std::vector<std::string>(std::vector<std::string>)>& order,
          bool whole_values) {
  switch (v.type()) {
    case json::value_t::object: {
      out.begin_object();
      std::vector<std::string> keys;
      for (const auto& [key, value] : v.items()) keys.push_back(key);
      for (const std::string& key : order(keys)) {
        out.key(key);
        if (whole_values && v[key].is_object())
          out.value(v[key]);
        else
          emit(v[key], out, order, whole_values);
      }
      out.end_object();
      return;
    }
    case json::value_t::array:
      out.begin_array();
      for (const json& e : v) emit(e, out, order, whole_values);
      out.end_array();
      return;
    case json::value_t::string:
      return out.string(v.get_ref<const std::string&>());
    case json::value_t::boolean:
      return out.boolean(v.get<bool>());
    case json::value_t::number_integer:
      return out.signed_number(v.get<std::int64_t>());
    case json::value_t::number_unsigned:
      return out.unsigned_number(v.get<std::uint64_t>());
    case json::value_t::number_float:
      return out.number(v.get<double>());
    default:
      return out.null();
  }
}

// Random values: objects with short plain keys, strings with escapes, multi-byte and invalid
// UTF-8, doubles of every kind (NaN and infinities are written null, as nlohmann writes them).
rc::Gen<json> any_json(int depth) {
  const auto text = rc::gen::oneOf(rc::gen::element<std::string>("", "ab", "a \"q\" b", "back\\slash", "tab\t",
                                                                 "line\nend", "\x01\x1f", "é ü", "\xff\xfe", "\x7f"),
                                   rc::gen::string<std::string>());
  const auto scalar = rc::gen::oneOf(
      rc::gen::map(text, [](std::string s) { return json(std::move(s)); }),
      rc::gen::map(rc::gen::arbitrary<double>(), [](double d) { return json(d); }),
      rc::gen::map(rc::gen::element(0.0, -0.0, 1.0, 1e300, 5e-324, std::numeric_limits<double>::quiet_NaN(),
                                    -std::numeric_limits<double>::infinity()),
                   [](double d) { return json(d); }),
      rc::gen::map(rc::gen::arbitrary<std::int64_t>(), [](std::int64_t i) { return json(i); }),
      rc::gen::map(rc::gen::arbitrary<std::uint64_t>(), [](std::uint64_t u) { return json(u); }),
      rc::gen::map(rc::gen::arbitrary<bool>(), [](bool b) { return json(b); }), rc::gen::just(json(nullptr)));
  if (depth == 0) return scalar;
  return rc::gen::exec([=] {
    const int kind = *rc::gen::inRange(0, 3);
    if (kind == 0) return *scalar;
    const int n = *rc::gen::inRange(0, 6);
    json out = kind == 1 ? json::array() : json::object();
    for (int k = 0; k < n; ++k) {
      const json e = *any_json(depth - 1);
      if (kind == 1)
        out.push_back(e);
      else
        out[std::string(1, static_cast<char>('a' + *rc::gen::inRange(0, 8))) +
            *rc::gen::element<std::string>("", "b", "_2")] = e;
    }
    return out;
  });
}

RC_GTEST_PROP(JsonSink, TextIsNlohmannsDumpAndTheValueItselfInAnyFieldOrder, ()) {
  const json v = *any_json(3);
  const bool whole = *rc::gen::arbitrary<bool>();
  // A permutation drawn by RapidCheck: each key swapped with itself or a later one.
  const auto shuffled = [](std::vector<std::string> keys) {
    for (std::size_t k = 0; k + 1 < keys.size(); ++k)
      std::swap(keys[k], keys[*rc::gen::inRange<std::size_t>(k, keys.size())]);
    return keys;
  };
  JsonText text;
  emit(v, text, shuffled, whole);
  RC_ASSERT(text.take() == dumped(v));
  JsonValueSink value;
  emit(v, value, shuffled, whole);
  const json built = value.take();
  // NaN is no JSON value: what is compared is what is written.
  RC_ASSERT(dumped(built) == dumped(v));
  if (dumped(v).find("null") == std::string::npos) RC_ASSERT(same_json(built, v));
}

TEST(JsonSink, FieldsSortedAsNlohmannSortsThemWhateverTheOrderWritten) {
  JsonText out;
  out.begin_object();
  out.field("witness", json{{"t", 0.5}});
  out.field("backend", "exact");
  out.key("mapping");
  out.write(std::array<int, 4>{0, 1, 2, 3});
  out.field("id", nullptr);
  out.field("stage", 3);
  out.field("count", std::size_t{7});
  out.field("t", 0.0);
  out.field("ok", true);
  out.end_object();
  EXPECT_EQ(
      out.take(),
      R"({"backend":"exact","count":7,"id":null,"mapping":[0,1,2,3],"ok":true,"stage":3,"t":0.0,"witness":{"t":0.5}})");
  // The writer starts afresh after take(), and after clear() from a value left half-written.
  out.begin_array();
  out.clear();
  out.string("a\"b");
  EXPECT_EQ(out.take(), R"("a\"b")");
}

TEST(JsonSink, AKeyTwiceOrAnUnbalancedValueIsALogicError) {
  JsonText text;
  text.begin_object();
  text.field("a", 1);
  text.field("b", 2);
  text.field("a", 3);
  EXPECT_THROW(text.end_object(), std::logic_error);
  text.clear();
  text.begin_object();
  EXPECT_THROW(text.take(), std::logic_error);
  EXPECT_THROW(text.end_array(), std::logic_error);
  EXPECT_THROW(text.key("needs \"escaping\""), std::logic_error);
  text.clear();
  EXPECT_THROW(text.key("a"), std::logic_error);

  JsonValueSink value;
  value.begin_object();
  value.field("a", 1);
  EXPECT_THROW(value.field("a", 2), std::logic_error);
  EXPECT_THROW(value.take(), std::logic_error);
  EXPECT_THROW(value.end_array(), std::logic_error);
  value.end_object();
  EXPECT_EQ(value.take(), json({{"a", 1}}));
}

TEST(JsonSink, AValueSinkAddsFieldsToAGivenObject) {
  json answer{{"id", "q1"}};
  JsonValueSink out(answer);
  out.field("verdict", "valid");
  out.key("orders");
  out.write(std::vector<std::array<int, 2>>{{0, 1}, {1, 0}});
  EXPECT_EQ(answer, json({{"id", "q1"}, {"verdict", "valid"}, {"orders", {{0, 1}, {1, 0}}}}));
  EXPECT_THROW(out.field("id", "again"), std::logic_error);
  json list = json::array();
  EXPECT_THROW(JsonValueSink{list}, std::logic_error);
}

}  // namespace
}  // namespace regrasp
