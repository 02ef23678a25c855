#include "cli_common.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "regrasp/experiments/backend_by_name.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/io/builtin_data.hpp"
#include "regrasp/io/json_format.hpp"
#include "regrasp/io/json_input.hpp"

namespace regrasp::cli {

namespace {

// A file's JSON, named where a built-in `kind` could be: UsageError naming `option`, the file
// and the reason when it cannot be read (and the built-ins, `names`, when it does not exist),
// or when it is not JSON by parse_json's rules.
nlohmann::json json_file(const std::string& name_or_file, const std::vector<std::string>& names,
                         const std::string& option, const std::string& kind) {
  std::error_code ec;
  const bool exists = std::filesystem::exists(name_or_file, ec);
  if (ec) throw UsageError(option + ": " + name_or_file + ": " + ec.message());
  if (!exists) {
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    throw UsageError(option + ": \"" + name_or_file + "\" is neither a built-in " + kind + " (" + list +
                     ") nor a readable file");
  }
  try {
    return parse_json(read_input_file(name_or_file, option), option + ": " + name_or_file);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace

NamedPolygon resolve_polygon(const std::string& name_or_file) {
  if (auto p = builtin_polygon(name_or_file)) return {name_or_file, std::move(*p)};
  const nlohmann::json j = json_file(name_or_file, builtin_polygon_names(), "--polygon", "polygon");
  return {std::filesystem::path(name_or_file).stem().string(), Polygon(polygon_from_json(j, name_or_file))};
}

Environment resolve_environment(const std::string& name_or_file) {
  if (auto builtin = builtin_environment(name_or_file)) return std::move(*builtin);
  const nlohmann::json j = json_file(name_or_file, builtin_environment_names(), "--environment", "environment");
  return environment_from_json(j, name_or_file);
}

void add_problem_options(po::options_description& options) {
  // clang-format off
  options.add_options()
    ("polygon", po::value<std::string>()->default_value("P1"), "built-in polygon (P1-P4, L, U, star, comb) or a JSON file: [[x,y],...] or {\"vertices\": [...]}")
    ("radius", po::value<std::string>(), "finger radius r (a number or exact \"p/q\")")
    ("radius-factor", po::value<std::string>(), "finger radius r = d_P / K (default K = 25)");
  // clang-format on
}

Problem problem_from_options(const po::variables_map& vm, std::string* polygon_name) {
  NamedPolygon p = resolve_polygon(vm["polygon"].as<std::string>());
  if (polygon_name) *polygon_name = p.name;
  if (vm.count("radius") && vm.count("radius-factor")) throw UsageError("give --radius or --radius-factor, not both");
  try {
    if (vm.count("radius"))
      return Problem(std::move(p.polygon),
                     FingerRadius::absolute(parse_rational(vm["radius"].as<std::string>(), "--radius")));
    Rational k = vm.count("radius-factor") ? parse_rational(vm["radius-factor"].as<std::string>(), "--radius-factor")
                                           : Rational(25);
    return Problem(std::move(p.polygon), FingerRadius::relative(k));
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

std::string radius_label(const po::variables_map& vm) {
  if (vm.count("radius")) return vm["radius"].as<std::string>();
  return "d/" + (vm.count("radius-factor") ? vm["radius-factor"].as<std::string>() : std::string("25"));
}

void add_backend_options(po::options_description& options) {
  // clang-format off
  options.add_options()
    ("backend", po::value<std::string>()->default_value("exact"), "decision backend: exact (certified, the default) or sampled (the thesis's, at --overlap)")
    ("overlap", po::value<double>()->default_value(0.95, "0.95"), "sampled backend: sample overlap o in [0,1) (docs/model.md section 7)");
  // clang-format on
}

std::unique_ptr<Backend> backend_from_options(const po::variables_map& vm) {
  const std::string backend = vm["backend"].as<std::string>();
  // The overlap is checked whichever backend is chosen: a bad value is a mistake either way.
  if (const double o = vm["overlap"].as<double>(); !(o >= 0 && o < 1))
    throw UsageError("--overlap: must be in [0, 1), got " + std::to_string(o));
  try {
    // `check` and `explain` bound a sampled stage's samples per line (--max-samples).
    const std::int64_t max_samples =
        vm.count("max-samples") ? vm["max-samples"].as<std::int64_t>() : sampled::kMaxSampleIntervals;
    return make_backend(backend, vm["overlap"].as<double>(), {}, max_samples);
  } catch (const InputError& e) {
    throw UsageError(std::string("--") + e.what());
  }
}

std::optional<po::variables_map> parse_subcommand(int argc, char** argv, const po::options_description& options,
                                                  const std::string& usage, const std::string& details,
                                                  const po::positional_options_description* positional) {
  po::options_description all;
  all.add(options);
  // clang-format off
  all.add_options()
    ("help,h", "show this help");
  // clang-format on
  po::variables_map vm;
  try {
    auto parser = po::command_line_parser(argc, argv).options(all);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), vm);
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  if (vm.count("help")) {
    std::cout << "usage: " << usage << "\n\n" << details << "\n\n" << all << '\n';
    return std::nullopt;
  }
  return vm;
}

Grasp parse_grasp_list(const std::string& text, const std::string& what) {
  auto parts = split_commas(text);
  if (parts.size() != 4)
    throw UsageError(what + ": expected four comma-separated finger parameters, got \"" + text + "\"");
  try {
    Grasp g;
    for (int i = 0; i < 4; ++i) {
      const std::string here = what + "[" + std::to_string(i) + "]";
      g[i] = FingerParameter::make(parse_rational(parts[i], here), here);
    }
    return g;
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

std::array<int, 4> parse_index_list(const std::string& text, const std::string& what) {
  auto parts = split_commas(text);
  if (parts.size() != 4) throw UsageError(what + ": expected four comma-separated finger indices 0-3");
  std::array<int, 4> p{};
  for (int i = 0; i < 4; ++i) {
    if (parts[i].size() != 1 || parts[i][0] < '0' || parts[i][0] > '3')
      throw UsageError(what + ": \"" + parts[i] + "\" is not a finger index 0-3");
    p[i] = parts[i][0] - '0';
  }
  try {
    check_permutation(p, what);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return p;
}

double parse_finite(const std::string& text, const std::string& what) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  // A long text is quoted by its start: a 10^5-digit number is not echoed whole.
  const std::string shown =
      text.size() > 40 ? text.substr(0, 40) + "…\" (" + std::to_string(text.size()) + " characters)" : text + "\"";
  // Whitespace is refused at either end alike (strtod would skip it before the number only).
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])) || end != begin + text.size() ||
      text.find_first_of("xXnNiI") != std::string::npos)
    throw UsageError(what + ": \"" + shown + " is not a finite decimal number");
  if (errno == ERANGE || !std::isfinite(v))
    throw UsageError(what + ": \"" + shown +
                     (std::isfinite(v) ? " is nearer zero than a double holds in full (below 2.2e-308)"
                                       : " is beyond the range of a double (about 1.8e308)"));
  return v;
}

void add_seed_option(po::options_description& options) {
  // clang-format off
  options.add_options()
    ("seed", po::value<std::string>()->default_value("1"), "random seed, 0 to 2^64-1");
  // clang-format on
}

std::uint64_t seed_option(const po::variables_map& vm) {
  const std::string text = vm["seed"].as<std::string>();
  if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos)
    throw UsageError("--seed: \"" + text + "\" is not a whole number from 0 to 2^64 - 1");
  errno = 0;
  const unsigned long long v = std::strtoull(text.c_str(), nullptr, 10);
  if (errno == ERANGE) throw UsageError("--seed: " + text + " is more than 2^64 - 1");
  return v;
}

int thread_count_option(const po::variables_map& vm) {
  const int threads = vm["threads"].as<int>();
  if (threads < 0 || threads > kMaxThreads)
    throw UsageError("--threads: must be 0 (all cores) to " + std::to_string(kMaxThreads) + ", got " +
                     std::to_string(threads));
  return threads;
}

std::string read_input_file(const std::filesystem::path& file, const std::string& option) {
  const std::string where = (option.empty() ? "" : option + ": ") + file.string();
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec) throw UsageError(where + ": " + ec.message());
  if (std::filesystem::is_directory(status)) throw UsageError(where + ": is a directory, not a file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw UsageError(where + ": cannot be read: " + std::strerror(errno));
  try {
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) throw UsageError(where + ": error reading it");
    return s.str();
  } catch (const std::ios_base::failure& e) {
    throw UsageError(where + ": error reading it: " + e.code().message());
  }
}

std::string read_input_text(const std::string& file, const std::string& option) {
  if (file != "-") return read_input_file(file, option);
  const std::string where = (option.empty() ? "" : option + ": ") + "the standard input";
  struct stat st {};
  if (::fstat(STDIN_FILENO, &st) == -1) throw UsageError("cannot read " + where + ": it is closed");
  if (S_ISDIR(st.st_mode)) throw UsageError("cannot read " + where + ": it is a directory");
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t got = ::read(STDIN_FILENO, buffer, sizeof buffer);
    if (got == 0) return text;
    if (got < 0) {
      if (errno == EINTR) continue;
      throw UsageError("error reading " + where + ": " + std::strerror(errno));
    }
    text.append(buffer, static_cast<std::size_t>(got));
  }
}

Progress::Progress(std::string label)
    : label_(std::move(label)),
      enabled_(::isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (enabled_) std::cerr << '\n';
}

void Progress::update(std::int64_t done, std::int64_t total, const std::string& detail) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "\r%s %lld/%lld (%3.0f%%) %.0fs elapsed, ~%.0fs left ", label_.c_str(),
                static_cast<long long>(done), static_cast<long long>(total),
                total > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total) : 100.0, elapsed, eta);
  std::cerr << buf << detail << "\033[K" << std::flush;
}

}  // namespace regrasp::cli
