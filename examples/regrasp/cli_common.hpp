// What the subcommands of `regrasp` share: exit statuses, problem options, backends, progress.
#pragma once

#include <boost/program_options.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "regrasp/decide/checker.hpp"
#include "regrasp/experiments/progress.hpp"
#include "regrasp/model/environment.hpp"
#include "regrasp/model/problem.hpp"
#include "regrasp/io/text_table.hpp"
#include "regrasp/sampled/sampled_checker.hpp"

namespace regrasp::cli {

/// Exit statuses (docs/model.md §13): every line/case answered; some case failed validation;
/// usage error or unreadable input.
inline constexpr int kExitOk = 0;
inline constexpr int kExitInvalidInput = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInternal = 3;  ///< out of memory, or a bug

/// A command-line mistake or an unreadable file: exit status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace po = boost::program_options;

/// A polygon named on the command line: a built-in name (P1–P4, L, U, star, comb) or a JSON file.
struct NamedPolygon {
  std::string name;
  Polygon polygon;
};

/// Resolves a built-in name or reads a polygon file. Unknown names and unreadable files are
/// UsageError; a file whose polygon is invalid is InputError.
NamedPolygon resolve_polygon(const std::string& name_or_file);

/// A built-in environment (open, cluttered, narrow_passage, slot) or an environment file. Unknown names
/// and unreadable files are UsageError; an invalid environment is InputError.
Environment resolve_environment(const std::string& name_or_file);

/// Adds --polygon, --radius and --radius-factor to `options`.
void add_problem_options(po::options_description& options);
/// The problem the options describe (default radius: d_P / 25).
Problem problem_from_options(const po::variables_map& vm, std::string* polygon_name = nullptr);
/// A short text for the radius the options chose, e.g. "d/25" or "0.4".
std::string radius_label(const po::variables_map& vm);

/// Adds --backend and --overlap.
void add_backend_options(po::options_description& options);
/// The backend the options name: exact (the default) or sampled at --overlap; UsageError for
/// another name or an overlap outside [0, 1).
std::unique_ptr<Backend> backend_from_options(const po::variables_map& vm);

/// Parses argv after the subcommand; prints help and returns nullopt for --help.
std::optional<po::variables_map> parse_subcommand(int argc, char** argv, const po::options_description& options,
                                                  const std::string& usage, const std::string& details,
                                                  const po::positional_options_description* positional = nullptr);

/// Four comma-separated finger parameters ("0.1,0.3,1/2,0.8").
Grasp parse_grasp_list(const std::string& text, const std::string& what);
/// Four comma-separated finger indices.
std::array<int, 4> parse_index_list(const std::string& text, const std::string& what);

/// The most worker threads an option may ask for: more than any machine this runs on has cores,
/// and few enough that creating them cannot exhaust the process's limits.
inline constexpr int kMaxThreads = 1024;
/// --threads: 0 (all cores) to kMaxThreads; UsageError otherwise.
int thread_count_option(const po::variables_map& vm);

/// `text` as a finite number, the whole of it ("15", "-2.5e3"; not "0x", "nan" or "inf"):
/// UsageError naming `what` otherwise.
double parse_finite(const std::string& text, const std::string& what);

/// The --seed option, declared as text by add_seed_option: a whole number 0 to 2^64 − 1 written
/// in decimal digits (a negative one would wrap around).
void add_seed_option(po::options_description& options);
std::uint64_t seed_option(const po::variables_map& vm);

/// The whole of a file the user gave (with `option`, when an option names it): UsageError naming
/// the option, the file and the reason (missing, a directory, unreadable, a read error).
std::string read_input_file(const std::filesystem::path& file, const std::string& option);
/// The same, "-" being the standard input (read by read(2): a closed one, a directory or a read
/// error such as EIO is an error, not an empty input).
std::string read_input_text(const std::string& file, const std::string& option);

/// A one-line progress display on stderr, shown only when stderr is a terminal.
class Progress {
 public:
  explicit Progress(std::string label);
  ~Progress();
  void update(std::int64_t done, std::int64_t total, const std::string& detail = "");
  bool enabled() const { return enabled_; }
  /// This display as the library's progress callback (it must outlive the callback's use).
  experiments::ProgressCallback callback() {
    return [this](std::int64_t done, std::int64_t total, const std::string& detail) { update(done, total, detail); };
  }

 private:
  std::string label_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace regrasp::cli
