// The line loop of the commands that answer JSON lines (query_lines.hpp).
#include "query_lines.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include "ordered_answers.hpp"

namespace regrasp::cli {
namespace {

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

// The default of --max-line-bytes: room for a polygon of 10^5 vertices in exact strings, while
// a runaway line cannot take the memory of the machine.
constexpr std::int64_t kDefaultMaxLineBytes = std::int64_t(16) << 20;

// The lines of a file descriptor, read by read(2) so that a read error (EIO, EISDIR) is seen
// as one: a stream would end quietly and the input would read as empty.
class LineSource {
 public:
  LineSource(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
  // The next line into `line` (without its newline), at most `max` bytes of it kept: a longer
  // line is read to its end and dropped (`too_long`). False at the end of the input.
  bool next(std::string& line, std::size_t max, bool& too_long) {
    line.clear();
    too_long = false;
    bool any = false;
    for (;;) {
      if (at_ == end_ && !fill()) return any;
      any = true;
      // The buffered bytes up to the line's end (or all of them), taken at once.
      const char* begin = buffer_ + at_;
      const auto* newline = static_cast<const char*>(std::memchr(begin, '\n', end_ - at_));
      const std::size_t count = newline ? static_cast<std::size_t>(newline - begin) : end_ - at_;
      const std::size_t kept = std::min(count, max - line.size());
      line.append(begin, kept);
      too_long = too_long || kept < count;
      at_ += count;
      if (newline) {
        ++at_;
        return true;
      }
    }
  }

 private:
  bool fill() {
    for (;;) {
      const ssize_t n = ::read(fd_, buffer_, sizeof buffer_);
      if (n >= 0) {
        at_ = 0, end_ = static_cast<std::size_t>(n);
        return n > 0;
      }
      if (errno != EINTR) throw UsageError("error reading " + name_ + ": " + std::strerror(errno));
    }
  }
  int fd_;
  std::string name_;
  char buffer_[1 << 16];
  std::size_t at_ = 0, end_ = 0;
};

// Closes a descriptor it opened.
struct OpenFile {
  int fd = -1;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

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

void add_oracle_limit_options(po::options_description& options) {
  const OracleLimits defaults;
  // clang-format off
  options.add_options()
    ("cache-bytes", po::value<std::int64_t>()->default_value(static_cast<std::int64_t>(defaults.cache_bytes)), "bytes of problems (polygon, radius and their bound checker) kept between lines, least recently used dropped first (default 1 GiB)")
    ("max-digits", po::value<std::int64_t>()->default_value(static_cast<std::int64_t>(defaults.max_digits)), "most decimal digits of one exact number in a query, and of the common denominator of a polygon's vertices; more is that line's error")
    ("max-samples", po::value<std::int64_t>()->default_value(1000000), "sampled backend: most sample intervals of one stage (at most 10^9); more is that line's error");
  // clang-format on
}

OracleLimits oracle_limits(const po::variables_map& vm) {
  const std::int64_t cache = vm["cache-bytes"].as<std::int64_t>(), digits = vm["max-digits"].as<std::int64_t>();
  if (cache < 0) throw UsageError("--cache-bytes: must be at least 0, got " + std::to_string(cache));
  if (digits < 1) throw UsageError("--max-digits: must be at least 1, got " + std::to_string(digits));
  // (--max-samples is the sampled backend's: backend_from_options reads it; checked here for both.)
  if (const std::int64_t samples = vm["max-samples"].as<std::int64_t>(); samples < 1 || samples > 1000000000)
    throw UsageError("--max-samples: must be in [1, 10^9], got " + std::to_string(samples));
  return OracleLimits{static_cast<std::size_t>(cache), static_cast<std::size_t>(digits)};
}

int answer_lines(const po::variables_map& vm, const LineResponder& respond) {
  return answer_lines(vm, vm["input"].as<std::string>(), respond);
}

namespace {

// Calls `line(text, number, error)` for each non-blank line of --input or `input`, in order;
// `error` is the message of a line too long to keep.
void for_each_line(const po::variables_map& vm, const std::string& input,
                   const std::function<void(std::string&, std::int64_t, std::optional<std::string>)>& line) {
  const std::int64_t max_line = vm["max-line-bytes"].as<std::int64_t>();
  if (max_line < 1) throw UsageError("--max-line-bytes: must be at least 1, got " + std::to_string(max_line));
  OpenFile file;
  const std::string name = input == "-" ? "the standard input" : input;
  if (input != "-") {
    if (std::filesystem::is_directory(input)) throw UsageError("cannot read " + input + ": it is a directory");
    file.fd = ::open(input.c_str(), O_RDONLY | O_CLOEXEC);
    if (file.fd < 0) throw UsageError("cannot read " + input + ": " + std::strerror(errno));
  } else {
    struct stat st {};
    if (::fstat(STDIN_FILENO, &st) == -1) throw UsageError("cannot read the standard input: it is closed");
    if (S_ISDIR(st.st_mode)) throw UsageError("cannot read the standard input: it is a directory");
  }
  LineSource in(input == "-" ? STDIN_FILENO : file.fd, name);
  std::string text;
  std::int64_t number = 0;
  bool too_long = false;
  while (in.next(text, static_cast<std::size_t>(max_line), too_long)) {
    ++number;
    if (!too_long && blank(text)) continue;
    line(text, number,
         too_long ? std::optional<std::string>("longer than " + std::to_string(max_line) + " bytes (--max-line-bytes)")
                  : std::nullopt);
  }
}

}  // namespace

int answer_lines(const po::variables_map& vm, const std::string& input, const LineResponder& respond) {
  int status = kExitOk;
  for_each_line(vm, input, [&](std::string& text, std::int64_t number, std::optional<std::string> error) {
    const LineAnswer answer = error ? line_error(number, *error) : respond(text, number);
    if (answer.error) status = kExitInvalidInput;
    std::cout << answer.text << '\n' << std::flush;
    if (!std::cout) throw UsageError("cannot write the answers: " + std::string(std::strerror(errno)));
  });
  return status;
}

void add_thread_option(po::options_description& options) {
  // clang-format off
  options.add_options()
    ("threads", po::value<int>()->default_value(1), "worker threads answering lines (0: all cores); answers stay in input order, each flushed once it and all before it are done; more than 1 reads ahead");
  // clang-format on
}

int line_threads(const po::variables_map& vm) {
  const int threads = thread_count_option(vm);
  return threads == 0 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : threads;
}

int answer_lines_in_threads(const po::variables_map& vm, int threads, const ResponderFactory& make_responder) {
  if (threads <= 1) return answer_lines(vm, make_responder());
  // The problem caches measure the heap by glibc's mallinfo2, which sets malloc up on its first
  // call where nothing has yet (under a sanitizer's allocator): not from several threads at once.
  (void)ProblemCache::heap_bytes();
  // Lines read ahead: enough to keep every worker busy while one slow line holds up the writing.
  OrderedAnswers answers(threads, make_responder, std::cout, std::size_t{64} * static_cast<std::size_t>(threads));
  for_each_line(vm, vm["input"].as<std::string>(),
                [&](std::string& text, std::int64_t number, std::optional<std::string> error) {
                  answers.add(std::move(text), number, std::move(error));
                });
  return answers.finish();
}

int answer_oracle_lines(const po::variables_map& vm, const Backend& backend, double sd, OracleLine line) {
  const int threads = line_threads(vm);
  OracleLimits limits = oracle_limits(vm);
  // Each worker keeps problems in an oracle of its own, with its share of --cache-bytes.
  limits.cache_bytes /= static_cast<std::size_t>(threads);
  return answer_lines_in_threads(vm, threads, [&]() -> LineResponder {
    auto oracle = std::make_shared<Oracle>(backend, sd, limits);
    return [oracle, line](std::string_view text, std::int64_t number) { return ((*oracle).*line)(text, number); };
  });
}

}  // namespace regrasp::cli
