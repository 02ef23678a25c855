// The line loop of `regrasp check`, `regrasp explain` and `regrasp plan --queries`: one JSON
// query per input line, one JSON line out for each, in order, each written before the next line
// is read (so that a later failure, or a kill, never loses an answer already given).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "cli_common.hpp"
#include "ordered_answers.hpp"
#include "regrasp/io/json_lines.hpp"
#include "regrasp/io/oracle.hpp"

namespace regrasp::cli {

/// --input (positional FILE, '-' for stdin) and --max-line-bytes.
void add_line_options(po::options_description& options);
/// --max-line-bytes alone (a command whose input file is another option's).
void add_max_line_option(po::options_description& options);

/// --cache-bytes and --max-digits, the oracle's limits (OracleLimits), and their values.
void add_oracle_limit_options(po::options_description& options);
OracleLimits oracle_limits(const po::variables_map& vm);

/// Reads the lines of `input` ('-': stdin), at most --max-line-bytes each, and writes
/// respond(line, number) for each non-blank one (a longer line is that line's error). Exit
/// status: 0 every line answered, 1 some line was an error; UsageError for unreadable input or
/// unwritable output.
int answer_lines(const po::variables_map& vm, const std::string& input, const LineResponder& respond);
/// The same with the input of --input.
int answer_lines(const po::variables_map& vm, const LineResponder& respond);

/// --threads for a command answering lines: 1 (the default) answers each line before reading the
/// next; more answer in worker threads (OrderedAnswers, ordered_answers.hpp), in input order.
void add_thread_option(po::options_description& options);
/// --threads's count, 0 read as the machine's cores.
int line_threads(const po::variables_map& vm);
/// answer_lines with the input of --input in `threads` workers, each responding with a
/// responder of its own from make_responder (made in its thread).
int answer_lines_in_threads(const po::variables_map& vm, int threads, const ResponderFactory& make_responder);

/// How an oracle answers a line: Oracle::answer_line (`check`) or Oracle::explain_line (`explain`).
using OracleLine = Oracle::Line (Oracle::*)(std::string_view, std::int64_t);
/// The lines of --input answered in --threads workers, each by an oracle of its own on `backend`
/// (motions at `sd`) with its share of --cache-bytes, and --max-digits.
int answer_oracle_lines(const po::variables_map& vm, const Backend& backend, double sd, OracleLine line);

}  // namespace regrasp::cli
