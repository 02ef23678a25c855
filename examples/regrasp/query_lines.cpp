// The line loop of the commands that answer JSON lines (query_lines.hpp).
#include "query_lines.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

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
    if (line.size() < max)
      line.push_back(static_cast<char>(c));
    else
      too_long = true;
  }
}

}  // namespace

void add_line_options(po::options_description& options) {
  // clang-format off
  options.add_options()
    ("input", po::value<std::string>()->default_value("-"), "JSON-lines file of queries ('-': stdin)");
  // clang-format on
  add_max_line_option(options);
}

void add_max_line_option(po::options_description& options) {
  // clang-format off
  options.add_options()
    ("max-line-bytes", po::value<std::int64_t>()->default_value(kDefaultMaxLineBytes), "longest input line answered; a longer one is answered with an error (default 16 MiB)");
  // clang-format on
}

int answer_lines(const po::variables_map& vm, const LineResponder& respond) {
  return answer_lines(vm, vm["input"].as<std::string>(), respond);
}

int answer_lines(const po::variables_map& vm, const std::string& input, const LineResponder& respond) {
  const std::int64_t max_line = vm["max-line-bytes"].as<std::int64_t>();
  if (max_line < 1) throw UsageError("--max-line-bytes: must be at least 1, got " + std::to_string(max_line));
  std::ifstream file;
  if (input != "-") {
    if (std::filesystem::is_directory(input)) throw UsageError("cannot read " + input + ": it is a directory");
    file.open(input);
    if (!file) throw UsageError("cannot read " + input + ": " + std::strerror(errno));
  } else if (::fcntl(STDIN_FILENO, F_GETFD) == -1) {
    throw UsageError("cannot read the standard input: it is closed");
  }
  std::istream& in = input == "-" ? std::cin : file;
  int status = kExitOk;
  std::string line;
  std::int64_t number = 0;
  bool too_long = false;
  for (;;) {
    try {
      if (!read_line(in, line, static_cast<std::size_t>(max_line), too_long)) break;
    } catch (const std::ios_base::failure& e) {
      throw UsageError("error reading " + (input == "-" ? std::string("the standard input") : input) + ": " +
                       e.code().message());
    }
    ++number;
    if (!too_long && blank(line)) continue;
    const LineAnswer answer =
        too_long ? line_error(number, "longer than " + std::to_string(max_line) + " bytes (--max-line-bytes)")
                 : respond(line, number);
    if (answer.error) status = kExitInvalidInput;
    std::cout << answer.text << '\n' << std::flush;
    if (!std::cout) throw UsageError("cannot write the answers: " + std::string(std::strerror(errno)));
  }
  if (in.bad()) throw UsageError("error reading " + (input == "-" ? std::string("the standard input") : input));
  return status;
}

}  // namespace regrasp::cli
