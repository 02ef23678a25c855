// The JSON forms of inputs: exact strings, the binary value of numbers, and clear errors.
#include <gtest/gtest.h>

#include "regrasp/model/input_error.hpp"
#include "regrasp/io/json_format.hpp"

namespace regrasp {
namespace {

using nlohmann::json;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonFormat, NumbersAreTheirDoublesAndStringsAreExact) {
  EXPECT_EQ(rational_from_json(json(0.1), "x"), exact_rational(0.1));
  EXPECT_EQ(rational_from_json(json("0.1"), "x"), Rational(1, 10));
  EXPECT_EQ(rational_from_json(json(3), "x"), Rational(3));
  EXPECT_EQ(rational_from_json(json("-2/6"), "x"), Rational(-1, 3));
}

TEST(JsonFormat, ErrorsNameTheVertexAndCoordinate) {
  EXPECT_NE(error_of([] {
              vertices_from_json(json::parse(R"([[0,0],[1,"x"],[0,1]])"), "polygon");
            }).find("polygon: vertex 1 y"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              vertices_from_json(json::parse(R"([[0,0],[1],[0,1]])"), "polygon");
            }).find("vertex 1: expected [x, y]"),
            std::string::npos);
  EXPECT_NE(error_of([] { vertices_from_json(json::parse(R"({"a":1})"), "polygon"); }).find("expected an array"),
            std::string::npos);
  EXPECT_NE(error_of([] { rational_from_json(json(true), "radius"); }).find("radius: expected a number"),
            std::string::npos);
}

TEST(JsonFormat, GraspsNeedFourParametersInTheUnitInterval) {
  EXPECT_NE(error_of([] { grasp_from_json(json::parse("[0.1,0.2,0.3]"), "from"); }).find("four finger parameters"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              grasp_from_json(json::parse("[0.1,0.2,0.3,1.5]"), "to");
            }).find("to[3]: finger parameter 3/2 is outside [0, 1)"),
            std::string::npos);
  EXPECT_NE(error_of([] { permutation_from_json(json::parse("[0,1,1,3]"), "order"); }).find("finger 1 appears twice"),
            std::string::npos);
  EXPECT_NE(error_of([] {
              permutation_from_json(json::parse("[0,1,2,7]"), "order");
            }).find("order[3]: 7 is not a finger index"),
            std::string::npos);
}

TEST(JsonFormat, RationalsRoundTrip) {
  for (const char* t : {"1/3", "-5/7", "0", "123456789012345678901234567890/7"}) {
    const Rational q = parse_rational(t, "q");
    EXPECT_EQ(rational_from_json(rational_to_json(q), "q"), q) << t;
  }
  EXPECT_TRUE(rational_to_json(Rational(1, 4)).is_number());  // exactly a double: a number
  EXPECT_TRUE(rational_to_json(Rational(1, 3)).is_string());
}

}  // namespace
}  // namespace regrasp
