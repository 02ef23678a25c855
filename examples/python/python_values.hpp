// Python objects as JSON values and back, without JSON text between them: what a query dict
// holds, read as parse_json would read the text `json.dumps` makes of it, and an answer as the
// objects `json.loads` makes of its text (docs/python.md, "Speed"). Anything the two might read
// differently is declined, and the caller goes through the text.
#pragma once

#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>

namespace regrasp {

/// `value` as a JSON value when it is plain: exactly a dict with str keys, a list or a tuple, a
/// str of valid Unicode, a bool, None, an int within 64 bits or a finite float, nested at most
/// kMaxJsonDepth deep. nullopt otherwise (numpy values, Fractions, a subclass, a NaN, a huge
/// int, an int key: json.dumps and the package's walk give those their meaning or their error).
std::optional<nlohmann::json> plain_json_of(pybind11::handle value);

/// `value` as the Python objects json.loads reads from its text (object keys in the text's
/// order, a non-finite double as None, which is how the text writes it).
pybind11::object python_of(const nlohmann::json& value);

}  // namespace regrasp
