// Whether two JSON values are equal with equal types all the way down: nlohmann's == takes 1
// and 1.0 (and 0.0 and -0.0) as equal, which a reader that must build the very value of another
// may not. Objects compare key by key in order (nlohmann's objects are sorted).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace regrasp::test {

inline bool same_json(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.type() != b.type()) return false;
  if (a.is_number_float()) return std::signbit(a.get<double>()) == std::signbit(b.get<double>()) && a == b;
  if (a.is_array() || a.is_object()) {
    if (a.size() != b.size()) return false;
    for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
      if ((a.is_object() && i.key() != j.key()) || !same_json(*i, *j)) return false;
    return true;
  }
  return a == b;
}

}  // namespace regrasp::test
