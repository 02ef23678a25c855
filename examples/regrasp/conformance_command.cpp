// `regrasp conformance generate` and `regrasp conformance score`: the conformance kit
// (docs/conformance.md) — a graded suite of hard cases with the oracle's answers, and the
// scorecard of another program's answers to it.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "output_files.hpp"
#include "regrasp/experiments/conformance_kit.hpp"
#include "regrasp/experiments/conformance_score.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::cli {
namespace {

constexpr const char* kUsage =
    "usage: regrasp conformance <generate|score> [options]   (regrasp conformance <kind> --help for each)\n\n"
    "  generate   write a graded suite of cases with the exact backend's answers, by category\n"
    "  score      score another program's answers to a suite: per category agreed, false accepts,\n"
    "             false rejects, undecided, missing, malformed\n";

// --kinds and --categories, each name checked (a usage error naming the known ones).
ConformanceSubset subset_option(const po::variables_map& vm) {
  try {
    return conformance_subset(vm["kinds"].as<std::string>(), vm["categories"].as<std::string>());
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

int generate(int argc, char** argv) {
  po::options_description options("conformance generate options");
  // clang-format off
  options.add_options()
    ("out", po::value<std::string>(), "the suite's directory (created): cases.jsonl, expected.jsonl, manifest.json")
    ("size", po::value<int>()->default_value(10), "cases per category (a built category may hold fewer)")
    ("kinds", po::value<std::string>()->default_value(""), "only cases of these kinds (comma list of grasp, parallel, sequential, move)")
    ("categories", po::value<std::string>()->default_value(""), "only cases of these categories (comma list)");
  // clang-format on
  add_seed_option(options);
  auto vm =
      parse_subcommand(argc, argv, options, "regrasp conformance generate --out DIR [options]",
                       "Writes a graded suite of oracle queries (cases.jsonl, the lines `regrasp check` reads) and\n"
                       "the exact backend's answers (expected.jsonl), with the categories and their counts in\n"
                       "manifest.json. The same seed and size give the same suite; --kinds and --categories draw\n"
                       "the part of it a checker answers (the manifest names them).");
  if (!vm) return kExitOk;
  if (!vm->count("out")) throw UsageError("--out: the suite's directory is required");
  const int size = (*vm)["size"].as<int>();
  if (size < 1 || size > 10000) throw UsageError("--size: between 1 and 10000 cases per category");
  const std::filesystem::path dir = (*vm)["out"].as<std::string>();
  const std::uint64_t seed = seed_option(*vm);
  const ConformanceSubset subset = subset_option(*vm);
  // The directory checked before the work; the three files then written as one set.
  prepare_output_directory(dir, "--out");
  Progress progress("conformance: categories");
  const auto suite = cases_of(
      generate_conformance_suite(seed, size, [&](int done, int total) { progress.update(done, total); }), subset);
  const ConformanceSuiteFiles files = conformance_suite_files(suite, seed, size, subset);
  write_files_atomically({{dir / "cases.jsonl", files.cases},
                          {dir / "expected.jsonl", files.expected},
                          {dir / "manifest.json", files.manifest}});
  std::cout << "conformance: " << suite.size() << " cases in " << dir.string() << '\n';
  return kExitOk;
}

int score(int argc, char** argv) {
  po::options_description options("conformance score options");
  // clang-format off
  options.add_options()
    ("suite", po::value<std::string>(), "the suite's directory (from `conformance generate`)")
    ("answers", po::value<std::string>(), "the other program's answers, one JSON line per case ('-': stdin)")
    ("out", po::value<std::string>(), "also write scorecard.md and scorecard.json into this directory (created)")
    ("worst", po::value<int>()->default_value(20), "disagreements listed as check lines")
    ("kinds", po::value<std::string>()->default_value(""), "score only cases of these kinds (comma list of grasp, parallel, sequential, move)")
    ("categories", po::value<std::string>()->default_value(""), "score only cases of these categories (comma list)");
  // clang-format on
  po::positional_options_description positional;
  positional.add("suite", 1).add("answers", 1);
  auto vm =
      parse_subcommand(argc, argv, options, "regrasp conformance score [options] DIR ANSWERS.jsonl",
                       "Compares another program's answers (lines with \"id\" and \"verdict\", any order) with\n"
                       "the suite's, of its --kinds and --categories (default all), prints the scorecard\n"
                       "(Markdown) and with --out writes it as scorecard.md and scorecard.json (nothing is written\n"
                       "without it). Both files are read strictly: a suite whose lines are not its own is\n"
                       "refused; answer lines that are not JSON, name no case or answer a case twice are listed\n"
                       "(a case answered twice counts as malformed). Exit status: 0 every verdict agrees and every\n"
                       "line was scored, 1 otherwise, 2 usage error or unreadable files.",
                       &positional);
  if (!vm) return kExitOk;
  if (!vm->count("suite") || !vm->count("answers")) throw UsageError("give the suite's directory and the answers file");
  const std::filesystem::path dir = (*vm)["suite"].as<std::string>();
  std::vector<ConformanceCase> suite;
  try {
    suite = read_conformance_suite(dir);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  const ConformanceSubset subset = subset_option(*vm);
  // The output set checked before the answers are read and scored.
  std::optional<std::filesystem::path> out;
  if (vm->count("out")) out = (*vm)["out"].as<std::string>();
  if (out) prepare_output_directory(*out, "--out");
  const std::string answers_path = (*vm)["answers"].as<std::string>();
  std::vector<std::string> lines;
  {
    std::istringstream in(read_input_text(answers_path, ""));
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  const ConformanceScore s = score_conformance(suite, lines, subset);
  const std::string markdown = scorecard_markdown(s, (*vm)["worst"].as<int>());
  // Both files or neither (output_files.hpp): never a new scorecard.md beside an old .json.
  if (out)
    write_files_atomically(
        {{*out / "scorecard.md", markdown}, {*out / "scorecard.json", scorecard_json(s).dump(2) + "\n"}});
  std::cout << markdown;
  return s.all_agree() ? kExitOk : kExitInvalidInput;
}

}  // namespace

int conformance_command(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  const std::string kind = argv[1];
  if (kind == "--help" || kind == "-h") {
    std::cout << kUsage;
    return kExitOk;
  }
  if (kind == "generate") return generate(argc - 1, argv + 1);
  if (kind == "score") return score(argc - 1, argv + 1);
  throw UsageError("unknown conformance command \"" + kind + "\" (generate or score)\n\n" + kUsage);
}

}  // namespace regrasp::cli
