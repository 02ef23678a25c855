// Plain JSON read in one pass: the common case of parse_json (json_input.hpp), where a query line
// is read once instead of three times (a byte scan, a first pass over its shape, a parse with a
// key check). The reader accepts only what the strict passes accept, and builds the same value;
// anything else it declines, and parse_json falls back on the passes, whose messages name what
// is wrong (docs/cli.md, "Input limits"). Speed: docs/speed.md, "The oracle's lines".
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

namespace regrasp {

/// `text` as one JSON value when it is plain: RFC 8259 JSON with nothing around it but spaces,
/// tabs and line ends; strings of printable ASCII without escapes; integers of at most 18
/// digits; other numbers finite doubles (a JSON number is the double nearest it, as strtod
/// gives it); no key twice in one object; nesting at most kMaxJsonDepth deep. The value has the
/// types nlohmann::json::parse gives (an integer is unsigned unless it has a minus sign, a
/// number with a fraction or an exponent a double). `first_pass`, when given, receives the SAX
/// events of the value as it is read (a float's text empty); if it refuses one (returns false
/// or throws InputError) the text is declined. nullopt whenever the text is declined; never
/// throws but std::bad_alloc.
std::optional<nlohmann::json> read_plain_json(std::string_view text,
                                              nlohmann::json_sax<nlohmann::json>* first_pass = nullptr);
/// The same read into `value`, whose storage is reused where the text's value has the same
/// shape (a stream of like lines read into one value allocates next to nothing); true when the
/// text is plain, and `value` is then what read_plain_json gives. When it is declined, false,
/// and `value` holds some JSON value.
bool read_plain_json_into(std::string_view text, nlohmann::json& value,
                          nlohmann::json_sax<nlohmann::json>* first_pass = nullptr);

}  // namespace regrasp
