// The line loop shared by `regrasp check` and `regrasp explain`: one JSON query per input line,
// one JSON line out for each, in order, each written before the next line is read (so that a
// later failure, or a kill, never loses an answer already given).
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>

#include "cli_common.hpp"
#include "regrasp/io/oracle.hpp"

namespace regrasp::cli {

/// --input (positional FILE, '-' for stdin) and --max-line-bytes.
void add_line_options(po::options_description& options);
/// Reads the lines of --input and writes respond(line, number) for each non-blank one. Exit
/// status: 0 every line answered, 1 some line was an error; UsageError for unreadable input or
/// unwritable output.
int answer_lines(const po::variables_map& vm, const std::function<Oracle::Line(std::string_view, std::int64_t)>& respond);

}  // namespace regrasp::cli
