// Reading JSON from users: one strict parser for the oracle's lines and for every JSON file the
// program reads (polygons, environments, study shards), so that all refuse the same things
// (docs/cli.md, "Input limits"): a NUL byte, invalid UTF-8, nesting deeper than a stated limit
// (the parsed value and its printing recurse), and a key repeated in one object (which a lenient
// reader resolves silently, last one wins).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace regrasp {

/// The deepest nesting of arrays and objects accepted: a query needs 4, a file 5.
inline constexpr int kMaxJsonDepth = 64;

/// A first pass over a text's shape (parse_json): SAX events that may refuse the text by throwing
/// InputError before its value is built.
class ShapePass : public nlohmann::json_sax<nlohmann::json> {
 public:
  /// Forgets the events seen so far: the text is read once more from its start.
  virtual void restart() = 0;
};

/// `text` as one JSON value. Throws InputError naming `what` and the byte at fault. A plain text
/// is read in one pass (read_plain_json, plain_json.hpp), any other by strict passes. With
/// `first_pass`, a SAX handler runs over the text before anything is built, so that it can refuse
/// (by throwing InputError) a shape whose parsed value would be far larger than the text.
nlohmann::json parse_json(std::string_view text, std::string_view what, ShapePass* first_pass = nullptr);
/// parse_json into `value`, its storage reused for a plain text (read_plain_json_into); throws as
/// parse_json does, `value` then holding some JSON value.
void parse_json_into(std::string_view text, std::string_view what, nlohmann::json& value,
                     ShapePass* first_pass = nullptr);

/// `text` with every byte outside printable ASCII written as \xHH: safe to put into a message
/// that is itself written as JSON (an error quoting invalid UTF-8 must not make the answer
/// unprintable).
std::string printable(std::string_view text);

}  // namespace regrasp
