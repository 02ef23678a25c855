#include "regrasp/io/json_input.hpp"

#include <cstdio>
#include <set>
#include <vector>

#include "regrasp/io/plain_json.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp {
namespace {

// Checks what the parser itself would accept or overflow on, before it builds anything: a NUL
// byte (std::string keeps it, a C reader would end the line there) and the nesting depth
// (brackets outside strings).
void scan(std::string_view text, std::string_view what) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\0') throw InputError(std::string(what) + ": a NUL byte at byte " + std::to_string(i + 1));
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"')
      in_string = true;
    else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth)
        throw InputError(std::string(what) + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                         " arrays and objects (at byte " + std::to_string(i + 1) + ")");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", u);
      out += buf;
    }
  }
  return out;
}

nlohmann::json parse_json(std::string_view text, std::string_view what, ShapePass* first_pass) {
  nlohmann::json value;
  parse_json_into(text, what, value, first_pass);
  return value;
}

void parse_json_into(std::string_view text, std::string_view what, nlohmann::json& value, ShapePass* first_pass) {
  using nlohmann::json;
  // Most texts are plain and read in one pass; the passes below give the rest their messages.
  if (read_plain_json_into(text, value, first_pass)) return;
  scan(text, what);
  // A syntax error stops the first pass quietly; the parse below names it.
  if (first_pass) {
    first_pass->restart();  // the plain reader may have given it part of the text
    (void)json::sax_parse(text.begin(), text.end(), first_pass, json::input_format_t::json, false);
  }
  // The keys met so far in each open object, innermost last.
  std::vector<std::set<std::string>> keys;
  auto callback = [&](int, json::parse_event_t event, json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
        keys.emplace_back();
        break;
      case json::parse_event_t::object_end:
        keys.pop_back();
        break;
      case json::parse_event_t::key: {
        const std::string& key = parsed.get_ref<const std::string&>();
        if (!keys.back().insert(key).second)
          throw InputError(std::string(what) + ": the key \"" + printable(key) + "\" appears twice in one object");
        break;
      }
      default:
        break;
    }
    return true;
  };
  try {
    value = json::parse(text.begin(), text.end(), callback);
  } catch (const json::exception& e) {
    // parse_error, or out_of_range for a number beyond the double range (1e400).
    throw InputError(std::string(what) + ": not valid JSON: " + printable(e.what()));
  }
}

}  // namespace regrasp
