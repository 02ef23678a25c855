// How often a text holds another (for tests that count the marks of a picture or a report).
#pragma once

#include <cstddef>
#include <string>

namespace regrasp::test {

inline std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace regrasp::test
