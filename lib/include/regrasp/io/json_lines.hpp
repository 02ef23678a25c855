// One JSON-lines answer: a query line in, one JSON line out, whatever goes wrong on the line
// (docs/cli.md, "Input limits"). The one place where `check`, `explain` and `plan --queries`
// read a line and turn its failures into that line's error.
#pragma once

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "regrasp/io/json_sink.hpp"

namespace regrasp {

/// A line's answer: `text` is JSON (no newline); `error` when it is {"id", "error": "line N: …"}.
struct LineAnswer {
  std::string text;
  bool error = false;
  bool out_of_memory = false;  // the error is "out of memory answering this line"
};

/// The answer to a query object (InputError or nlohmann::json::exception for a bad one).
using QueryResponder = std::function<nlohmann::json(const nlohmann::json& query)>;
/// The answer to a query object written into a sink (json_sink.hpp) as it is made; throws as a
/// QueryResponder does, what it wrote then left unused.
using SinkResponder = std::function<void(const nlohmann::json& query, JsonSink& out)>;

/// Line `number` (1-based) answered by `respond`. The text is read by parse_json's strict rules,
/// after a first pass over its shape: arrays of at most 8 entries and objects of at most 32
/// fields, but for a polygon's vertices and anything under "environment" (a long list elsewhere
/// is refused before it is parsed). Never throws: a bad line, a bad query, running out of memory
/// or an internal error is the line's error, {"id", "error": "line N: …"} with the line's id when
/// it is a string (else null; kept when memory runs out), invalid UTF-8 in the message written escaped.
LineAnswer answer_json_line(std::string_view line, std::int64_t number, const SinkResponder& respond);
LineAnswer answer_json_line(std::string_view line, std::int64_t number, const QueryResponder& respond);

/// The error answer of line `number` that could not be read at all (too long, say): id null.
LineAnswer line_error(std::int64_t number, const std::string& message);

}  // namespace regrasp
