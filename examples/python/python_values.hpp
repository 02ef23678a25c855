// Python objects as JSON values and back, without JSON text between them: what a query dict
// holds, read as parse_json would read the text `json.dumps` makes of it, and an answer as the
// objects `json.loads` makes of its text (docs/python.md, "Speed"). Anything the two might read
// differently is declined, and the caller goes through the text.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "regrasp/io/json_sink.hpp"

namespace regrasp {

/// `value` as a JSON value when it is plain: exactly a dict with str keys, a list or a tuple, a
/// str of valid Unicode, a bool, None, an int within 64 bits or a finite float, nested at most
/// kMaxJsonDepth deep. nullopt otherwise (numpy values, Fractions, a subclass, a NaN, a huge
/// int, an int key: json.dumps and the package's walk give those their meaning or their error).
std::optional<nlohmann::json> plain_json_of(pybind11::handle value);

/// `value` as the Python objects json.loads reads from its text (object keys in the text's
/// order, a non-finite double as None, which is how the text writes it).
pybind11::object python_of(const nlohmann::json& value);

/// A value written (an oracle's answer, say) as the objects python_of makes of it, without a JSON
/// value between: each dict's keys sorted as the text's are.
class PythonSink final : public JsonSink {
 public:
  void begin_object() override;
  void end_object() override;
  void begin_array() override;
  void end_array() override;
  void key(std::string_view name) override;
  void string(std::string_view text) override;
  void signed_number(std::int64_t n) override;
  void unsigned_number(std::uint64_t n) override;
  void number(double x) override;
  void boolean(bool b) override;
  void null() override;
  void value(const nlohmann::json& v) override;

  /// The value written (the whole of it).
  pybind11::object take();

 private:
  struct Level {
    bool object = false;
    std::vector<std::pair<std::string, pybind11::object>> fields;  // an object's, as written
    pybind11::list items;                                          // an array's
    std::string key;                                               ///< the key it goes under in its parent object
  };
  void open(bool object);
  void put(pybind11::object v);
  std::vector<Level> levels_;
  std::string key_;
  pybind11::object root_;
};

}  // namespace regrasp
