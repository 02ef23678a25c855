// `regrasp check`: the oracle. One JSON query per line in, one JSON answer per line out.
// Every line is answered, in order, and each answer is written out before the next line is
// read, so that a later failure (or a kill) never loses an answer already given.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::cli {
namespace {

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

// The default of --max-line-bytes: room for a polygon of 10^5 vertices in exact strings, while
// a runaway line cannot take the memory of the machine.
constexpr std::int64_t kDefaultMaxLineBytes = std::int64_t(16) << 20;

// The next line of `in` into `line` (without its newline), at most `max` bytes of it kept: a
// longer line is read to its end and dropped (`too_long`). False at the end of the input.
bool read_line(std::istream& in, std::string& line, std::size_t max, bool& too_long) {
  line.clear();
  too_long = false;
  std::streambuf* buf = in.rdbuf();
  bool any = false;
  for (;;) {
    const int c = buf->sbumpc();
    if (c == std::char_traits<char>::eof()) {
      in.setstate(std::ios::eofbit);
      return any;
    }
    any = true;
    if (c == '\n') return true;
    if (line.size() < max) line.push_back(static_cast<char>(c));
    else too_long = true;
  }
}

}  // namespace

int check_command(int argc, char** argv) {
  po::options_description options("check options");
  add_backend_options(options);
  options.add_options()
    ("input", po::value<std::string>()->default_value("-"), "JSON-lines file of queries ('-': stdin)")
    ("sd", po::value<std::string>()->default_value("0.1"),
     "sampled backend: largest sample distance of motions (move queries, regrasps among obstacles)")
    ("max-line-bytes", po::value<std::int64_t>()->default_value(kDefaultMaxLineBytes),
     "longest input line answered; a longer one is answered with an error (default 16 MiB)");
  po::positional_options_description positional;
  positional.add("input", 1);
  auto vm = parse_subcommand(
      argc, argv, options, "regrasp check [options] [FILE]",
      "Answers one JSON query per input line with one JSON line, in order (blank lines are skipped).\n"
      "A query: {\"id\", \"polygon\" ([[x,y],...], {\"vertices\": [[x,y],...]} or \"P1\"), \"radius\" (r or {\"factor\": K}),\n"
      "  \"query\": \"grasp\", \"grasp\": [s1,s2,s3,s4]}  or\n"
      "  \"query\": \"regrasp\", \"method\": \"parallel\"|\"sequential\", \"from\", \"to\",\n"
      "  optional \"order\" [i,j,k,l], \"mapping\" (\"given\"|\"thesis\"), \"interpolation\" (\"shortest\"|\"direct\"),\n"
      "  and among obstacles \"environment\" (a built-in name or {\"bounds\", \"obstacles\"}) with \"placement\" [x,y,theta]}  or\n"
      "  \"query\": \"move\", \"grasp\", \"environment\", \"from\" and \"to\" [x,y,theta], optional \"rotation\"\n"
      "  (\"direct\"|\"shortest\")}: is the body collision-free for every t (exact) or at the sd samples (sampled)?\n"
      "A finger may be an exact contact, {\"edge\": i, \"lambda\": l} or {\"vertex\": j, \"direction\": [dx, dy]}\n"
      "  (in a regrasp all eight, each finger standing or moving within one edge).\n"
      "Numbers may be exact strings (\"1/3\", \"0.1\"). A line that cannot be decided is answered with\n"
      "{\"id\", \"error\": \"line N: ...\"}: bad JSON, invalid UTF-8, a NUL byte, a key given twice, nesting\n"
      "deeper than 64, a line longer than --max-line-bytes. Exit status: 0 every line answered, 1 some line\n"
      "was an error, 2 usage error, unreadable input or unwritable output.",
      &positional);
  if (!vm) return kExitOk;
  const auto backend = backend_from_options(*vm);
  const double sd = parse_finite((*vm)["sd"].as<std::string>(), "--sd");
  if (!(sd > 0)) throw UsageError("--sd: must be a positive finite number");
  const std::int64_t max_line = (*vm)["max-line-bytes"].as<std::int64_t>();
  if (max_line < 1) throw UsageError("--max-line-bytes: must be at least 1, got " + std::to_string(max_line));
  const std::string input = (*vm)["input"].as<std::string>();
  std::ifstream file;
  if (input != "-") {
    if (std::filesystem::is_directory(input)) throw UsageError("cannot read " + input + ": it is a directory");
    file.open(input);
    if (!file) throw UsageError("cannot read " + input + ": " + std::strerror(errno));
  } else if (::fcntl(STDIN_FILENO, F_GETFD) == -1) {
    throw UsageError("cannot read the standard input: it is closed");
  }
  std::istream& in = input == "-" ? std::cin : file;
  Oracle oracle(*backend, sd);
  int status = kExitOk;
  std::string line;
  std::int64_t number = 0;
  bool too_long = false;
  for (;;) {
    try {
      if (!read_line(in, line, static_cast<std::size_t>(max_line), too_long)) break;
    } catch (const std::ios_base::failure& e) {
      throw UsageError("error reading " + (input == "-" ? std::string("the standard input") : input) + ": " + e.code().message());
    }
    ++number;
    if (!too_long && blank(line)) continue;
    Oracle::Line answer = too_long ? Oracle::Line{nlohmann::json{{"id", nullptr},
                                                                 {"error", "line " + std::to_string(number) +
                                                                               ": longer than " + std::to_string(max_line) +
                                                                               " bytes (--max-line-bytes)"}}.dump(),
                                                  true}
                                   : oracle.answer_line(line, number);
    if (answer.error) status = kExitInvalidInput;
    std::cout << answer.text << '\n' << std::flush;
    if (!std::cout) throw UsageError("cannot write the answers: " + std::string(std::strerror(errno)));
  }
  if (in.bad()) throw UsageError("error reading " + (input == "-" ? std::string("the standard input") : input));
  return status;
}

}  // namespace regrasp::cli
