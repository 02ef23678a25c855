// The independent implementation's cases on simple polygons (tests/data/conformance/nonconvex_*),
// read for the tests of the parts built so far: each query with its expected answer, its polygon
// in double and its radius r = d_P / K.
#pragma once

#include <algorithm>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "regrasp/model/vec2.hpp"

namespace regrasp::test {

struct NonconvexCase {
  nlohmann::json query, expected;
  std::vector<Vec2> vertices;
  double r = 0;
};

/// Calls `visit` with every case, in file order.
inline void for_each_nonconvex_case(const std::function<void(const NonconvexCase&)>& visit) {
  std::ifstream cases(std::string(REGRASP_TEST_DATA) + "/conformance/nonconvex_cases.jsonl"),
      expected(std::string(REGRASP_TEST_DATA) + "/conformance/nonconvex_expected.jsonl");
  for (std::string q, e; std::getline(cases, q) && std::getline(expected, e);) {
    NonconvexCase c{nlohmann::json::parse(q), nlohmann::json::parse(e), {}, 0};
    for (const auto& p : c.query["polygon"]) c.vertices.push_back({p[0].get<double>(), p[1].get<double>()});
    double diameter = 0;
    for (const Vec2& a : c.vertices)
      for (const Vec2& b : c.vertices) diameter = std::max(diameter, norm(a - b));
    c.r = diameter / c.query["radius"]["factor"].get<double>();
    visit(c);
  }
}

}  // namespace regrasp::test
