// `regrasp study sampling` and `regrasp study merge`: the paired study of what the thesis's
// sampling misses, against the exact oracle (docs/sampling-study.md).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "cli_common.hpp"
#include "output_files.hpp"
#include "commands.hpp"
#include "regrasp/model/input_error.hpp"
#include "regrasp/model/random_polygon.hpp"
#include "regrasp/experiments/collision_study.hpp"
#include "regrasp/experiments/study_file.hpp"
#include "regrasp/io/json_format.hpp"
#include "roadmap_cli.hpp"
#include "regrasp/experiments/study_report.hpp"

namespace regrasp::cli {
namespace {

using namespace regrasp::experiments;

constexpr const char* kStudyUsage =
    "usage: regrasp study <sampling|collision|merge> [options]   (regrasp study <kind> --help for each)\n\n"
    "  sampling   decide the same regrasp pairs with the sampled backend at every overlap and with\n"
    "             the exact backend; report false accepts and rejects, missed failing intervals,\n"
    "             the effect on grasp graphs and the time per decision\n"
    "  collision  decide the roadmaps' motions by samples at every sd and for every t; report the\n"
    "             collisions the samples let through and the sampled roadmaps' false edges\n"
    "  merge      combine the raw files of --shard runs (of either study) into what one run writes\n";

// Comma-separated values as numbers; their ranges, order and count are the study's limits
// (check_spec below), checked once for options and files alike.
std::vector<int> parse_whole_numbers(const std::string& text, const std::string& what) {
  std::vector<int> out;
  for (const auto& part : split_commas(text)) {
    std::size_t used = 0;
    int v = 0;
    try {
      v = std::stoi(part, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (part.empty() || used != part.size()) throw UsageError(what + ": \"" + part + "\" is not a whole number");
    out.push_back(v);
  }
  return out;
}

std::vector<double> parse_numbers(const std::string& text, const std::string& what) {
  std::vector<double> out;
  for (const auto& part : split_commas(text)) out.push_back(parse_finite(part, what));
  return out;
}

// The study's files into `dir`, all or none (prepare_output_directory has made it).
void write_files(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::pair<std::filesystem::path, std::string>> paths;
  for (const auto& [name, content] : files) paths.emplace_back(dir / name, content);
  write_files_atomically(paths);
}

// A spec's check, its errors as usage errors naming the option: the spec's field names are the
// options' ("radius_factors" is --radius-factors).
template <class Check>
void check_as_options(Check&& check) {
  try {
    check();
  } catch (const InputError& e) {
    std::string message = e.what();
    const std::size_t end = message.find_first_of(": (");
    std::replace(message.begin(), message.begin() + static_cast<std::ptrdiff_t>(end), '_', '-');
    throw UsageError("--" + message);
  }
}

// --shard K/N, or the whole study.
Shard shard_option(const po::variables_map& vm) {
  try {
    return vm.count("shard") ? parse_shard(vm["shard"].as<std::string>()) : Shard{};
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

std::string shard_file_name(const Shard& s) {
  return "study-shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".jsonl";
}

// --polygons, --random and --random-shape: the study's polygons. A file is labelled by its stem, or by its path
// as given where two files share a stem.
std::vector<StudyPolygon> study_polygons(const po::variables_map& vm) {
  std::vector<StudyPolygon> polygons;
  std::vector<std::string> given;
  for (const auto& name : split_commas(vm["polygons"].as<std::string>()))
    if (!name.empty()) {
      NamedPolygon p = resolve_polygon(name);
      polygons.push_back({p.name, std::move(p.polygon)});
      given.push_back(name);
    }
  std::map<std::string, int> uses;
  for (const auto& p : polygons) ++uses[p.name];
  for (std::size_t k = 0; k < polygons.size(); ++k)
    if (uses[polygons[k].name] > 1 && given[k] != polygons[k].name) polygons[k].name = given[k];
  const int random = vm["random"].as<int>();
  if (random < 0 || random > 1000) throw UsageError("--random: must be between 0 and 1000");
  const std::string shape = vm["random-shape"].as<std::string>();
  if (shape != "convex" && shape != "simple")
    throw UsageError("--random-shape: must be convex or simple, got \"" + shape + "\"");
  // Convex ones keep their streams and names (R1, R2, …); simple ones have their own (S1, S2, …).
  for (int k = 1; k <= random; ++k) {
    if (shape == "convex") {
      Rng rng = Rng::stream(seed_option(vm), stream_key("random polygon " + std::to_string(k)));
      polygons.push_back({std::string("R").append(std::to_string(k)), random_convex_polygon(rng)});
    } else {
      Rng rng = Rng::stream(seed_option(vm), stream_key("random simple polygon " + std::to_string(k)));
      polygons.push_back({std::string("S").append(std::to_string(k)), Polygon(random_simple_polygon(rng))});
    }
  }
  if (polygons.empty()) throw UsageError("--polygons/--random: no polygon to study");
  return polygons;
}

int sampling(int argc, char** argv) {
  po::options_description options("study sampling options");
  // clang-format off
  options.add_options()
    ("polygons", po::value<std::string>()->default_value("P1,P2,P3,P4"), "comma-separated built-in names or polygon files (\"\" for none)")
    ("random", po::value<int>()->default_value(0), "add this many seeded random polygons (R1, R2, ... convex; S1, S2, ... simple)")
    ("random-shape", po::value<std::string>()->default_value("convex"), "the random polygons' shape: convex, or simple (star-shaped, with a reflex vertex)")
    ("radius-factors", po::value<std::string>()->default_value("25,75"), "finger radii r = d_P / K, comma-separated K")
    ("overlaps", po::value<std::string>()->default_value("0.5,0.8,0.9,0.95,0.97,0.99,0.999"), "sample overlaps in [0, 1), increasing")
    ("interpolations", po::value<std::string>()->default_value("shortest,direct"), "finger travels to study")
    ("runs", po::value<int>()->default_value(25), "grasp graphs per polygon and radius")
    ("grasps", po::value<int>()->default_value(50), "valid grasps per graph")
    ("mapping", po::value<std::string>()->default_value("thesis"), "finger mapping: thesis or given")
    ("max-attempts", po::value<std::int64_t>()->default_value(1000000), "give up after this many draws per graph")
    ("threads", po::value<int>()->default_value(0), "worker threads (0: all cores); results do not depend on it")
    ("shard", po::value<std::string>(), "K/N: run only part K of N and write its raw file for `study merge`")
    ("no-timing", "do not measure time: every output file is then reproducible byte for byte")
    ("out", po::value<std::string>()->default_value("study"), "output directory");
  // clang-format on
  add_seed_option(options);
  auto vm = parse_subcommand(
      argc, argv, options, "regrasp study sampling [options]",
      "For every polygon, radius and run, draws --grasps grasps valid for the exact backend and decides\n"
      "every pair with both methods and interpolations: by the sampled backend at every overlap and\n"
      "by the exact backend. Writes into --out: study.jsonl (raw), sampling.csv, graphs.csv,\n"
      "timing.csv, report.md, report.html (the report and its plots as one page), false_accepts.svg,\n"
      "time_per_decision.svg. With --shard K/N only\n"
      "study-shard-K-of-N.jsonl is written; `regrasp study merge` makes the rest.");
  if (!vm) return kExitOk;

  SamplingStudySpec spec;
  spec.polygons = study_polygons(*vm);
  spec.radius_factors = parse_whole_numbers((*vm)["radius-factors"].as<std::string>(), "--radius-factors");
  spec.overlaps = parse_numbers((*vm)["overlaps"].as<std::string>(), "--overlaps");
  spec.interpolations.clear();
  try {
    for (const auto& i : split_commas((*vm)["interpolations"].as<std::string>()))
      spec.interpolations.push_back(parse_interpolation(i, "--interpolations"));
    spec.mapping = parse_mapping_rule((*vm)["mapping"].as<std::string>(), "--mapping");
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  spec.runs = (*vm)["runs"].as<int>();
  spec.grasps = (*vm)["grasps"].as<int>();
  spec.seed = seed_option(*vm);
  spec.max_attempts = (*vm)["max-attempts"].as<std::int64_t>();
  spec.timing = !vm->count("no-timing");
  check_as_options([&] { check_spec(spec); });
  const int threads = thread_count_option(*vm);
  const Shard shard = shard_option(*vm);
  const std::filesystem::path out((*vm)["out"].as<std::string>());
  prepare_output_directory(out, "--out");

  Progress progress("study sampling: pairs");
  std::vector<UnitResult> results = run_units(spec, shard, threads, progress.callback());
  if (shard.count > 1) {
    write_files(out, {{shard_file_name(shard), raw_study_text(spec, shard, results)}});
    std::cout << "shard " << shard.index << "/" << shard.count << ": " << results.size() << " of "
              << study_units(spec).size() << " units written to " << (out / shard_file_name(shard)).string()
              << "; combine the shards with `regrasp study merge`\n";
    return kExitOk;
  }
  write_files(out, study_files(StudyData{std::move(spec), std::move(results)}));
  std::cout << "written to " << out.string()
            << "/ (report.md, report.html, sampling.csv, graphs.csv, study.jsonl, plots)\n";
  return kExitOk;
}

int collision(int argc, char** argv) {
  po::options_description options("study collision options");
  // clang-format off
  options.add_options()
    ("polygons", po::value<std::string>()->default_value("P1,P2"), "comma-separated built-in names or polygon files")
    ("radius-factors", po::value<std::string>()->default_value("25,75"), "finger radii r = d_P / K, comma-separated K")
    ("environments", po::value<std::string>()->default_value("cluttered"), "comma-separated built-in workspaces (open, cluttered, narrow_passage, slot) or environment files")
    ("sds", po::value<std::string>()->default_value("0.9,0.5,0.1,0.05,0.01"), "largest sample distances, comma-separated")
    ("methods", po::value<std::string>()->default_value("all"), "connection methods: all, or a list such as Sp,Mp,Cs")
    ("runs", po::value<int>()->default_value(3), "roadmaps per polygon, radius and environment")
    ("nodes", po::value<int>()->default_value(20), "roadmap nodes")
    ("grasps", po::value<int>()->default_value(20), "valid grasps per grasp graph")
    ("max-attempts", po::value<std::int64_t>()->default_value(1000000), "give up after this many draws per graph")
    ("threads", po::value<int>()->default_value(0), "worker threads (0: all cores); results do not depend on it")
    ("shard", po::value<std::string>(), "K/N: run only part K of N and write its raw file for `study merge`")
    ("out", po::value<std::string>()->default_value("collision-study"), "output directory");
  // clang-format on
  add_seed_option(options);
  auto vm = parse_subcommand(
      argc, argv, options, "regrasp study collision [options]",
      "For every polygon, radius, environment and run, builds a grasp graph (exact) and for each method the\n"
      "exact roadmap, recording every motion it attempts decided by the samples at every --sds value and\n"
      "for every t; then the sampled roadmap at each sd, each of its edges decided exactly. Writes into\n"
      "--out: collision.jsonl (raw), collision.csv, collision_by_motion.csv, collision_edges.csv,\n"
      "report.md, report.html (the report and its plot as one page), false_free.svg. With --shard K/N\n"
      "only collision-shard-K-of-N.jsonl is written.");
  if (!vm) return kExitOk;
  CollisionStudySpec spec;
  for (const auto& name : split_commas((*vm)["polygons"].as<std::string>()))
    if (!name.empty()) {
      NamedPolygon p = resolve_polygon(name);
      spec.polygons.push_back({p.name, std::move(p.polygon)});
    }
  for (const auto& name : split_commas((*vm)["environments"].as<std::string>()))
    if (!name.empty()) spec.environments.push_back({name, environment_to_json(resolve_environment(name))});
  spec.radius_factors = parse_whole_numbers((*vm)["radius-factors"].as<std::string>(), "--radius-factors");
  spec.sds = parse_numbers((*vm)["sds"].as<std::string>(), "--sds");
  const std::string methods = (*vm)["methods"].as<std::string>();
  if (methods == "all") {
    spec.methods = all_connection_methods();
  } else {
    for (const auto& m : split_commas(methods)) {
      const MethodChoice c = parse_method_choice(m, "--methods");
      spec.methods.emplace_back(c.connection, c.method);
    }
  }
  spec.runs = (*vm)["runs"].as<int>();
  spec.nodes = (*vm)["nodes"].as<int>();
  spec.grasps = (*vm)["grasps"].as<int>();
  spec.max_attempts = (*vm)["max-attempts"].as<std::int64_t>();
  spec.seed = seed_option(*vm);
  check_as_options([&] { check_collision_spec(spec); });
  const int threads = thread_count_option(*vm);
  const Shard shard = shard_option(*vm);
  const std::filesystem::path out((*vm)["out"].as<std::string>());
  prepare_output_directory(out, "--out");
  Progress progress("study collision: units");
  std::vector<CollisionUnit> units = run_collision_units(spec, shard, threads, progress.callback());
  if (shard.count > 1) {
    const std::string name =
        "collision-shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count) + ".jsonl";
    write_files(out, {{name, raw_collision_text(spec, shard, units)}});
    std::cout << "shard " << shard.index << "/" << shard.count << ": " << units.size() << " of "
              << collision_unit_count(spec) << " units written to " << (out / name).string()
              << "; combine the shards with `regrasp study merge`\n";
    return kExitOk;
  }
  write_files(out, collision_study_files(CollisionStudy{std::move(spec), std::move(units)}));
  std::cout << "written to " << out.string()
            << "/ (report.md, report.html, collision.csv, collision_by_motion.csv, collision_edges.csv, "
            << "collision.jsonl, false_free.svg)\n";
  return kExitOk;
}

int merge(int argc, char** argv) {
  po::options_description options("study merge options");
  // clang-format off
  options.add_options()
    ("out", po::value<std::string>()->default_value("study"), "output directory")
    ("inputs", po::value<std::vector<std::string>>()->multitoken(), "shard files, or directories holding study-shard-*.jsonl files");
  // clang-format on
  po::positional_options_description positional;
  positional.add("inputs", -1);
  auto vm =
      parse_subcommand(argc, argv, options, "regrasp study merge [--out DIR] INPUT...",
                       "Reads the raw files of `study sampling --shard K/N` or `study collision --shard K/N` runs\n"
                       "(all N of them) and writes exactly what one unsharded run writes. Inputs are files or\n"
                       "directories (their study-shard-*.jsonl or collision-shard-*.jsonl files).",
                       &positional);
  if (!vm) return kExitOk;
  if (!vm->count("inputs")) throw UsageError("give the shard files or directories to merge");
  std::vector<std::filesystem::path> files;
  for (const auto& input : (*vm)["inputs"].as<std::vector<std::string>>()) {
    const std::filesystem::path p(input);
    if (std::filesystem::is_directory(p)) {
      std::vector<std::filesystem::path> found;
      for (const auto& e : std::filesystem::directory_iterator(p)) {
        const std::string name = e.path().filename().string();
        if ((name.rfind("study-shard-", 0) == 0 || name.rfind("collision-shard-", 0) == 0) &&
            e.path().extension() == ".jsonl")
          found.push_back(e.path());
      }
      if (found.empty())
        throw UsageError(input + ": no study-shard-*.jsonl or collision-shard-*.jsonl file in this directory");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else {
      files.push_back(p);
    }
  }
  std::vector<std::string> texts;
  for (const auto& f : files) texts.push_back(read_input_file(f, ""));
  // The first file's header says which study; every file must be of that one.
  const bool collisions = is_collision_study(texts.front());
  auto kind = [](bool collision) { return collision ? "a collision-study shard" : "a sampling-study shard"; };
  for (std::size_t k = 1; k < files.size(); ++k)
    if (is_collision_study(texts[k]) != collisions)
      throw UsageError(files[k].string() + " is not " + kind(collisions) + " as " + files.front().string() +
                       " is: merge the shards of one study at a time");
  std::vector<std::pair<std::string, std::string>> merged;
  if (collisions) {
    std::vector<RawCollisionStudy> shards;
    for (std::size_t k = 0; k < files.size(); ++k)
      shards.push_back(parse_raw_collision_study(texts[k], files[k].string()));
    merged = collision_study_files(merge_collision_shards(std::move(shards)));
  } else {
    std::vector<RawStudy> shards;
    for (std::size_t k = 0; k < files.size(); ++k) shards.push_back(parse_raw_study(texts[k], files[k].string()));
    merged = study_files(merge_shards(std::move(shards)));
  }
  const std::filesystem::path out((*vm)["out"].as<std::string>());
  prepare_output_directory(out, "--out");
  write_files(out, merged);
  std::cout << "merged " << files.size() << (files.size() == 1 ? " file" : " files") << " into " << out.string()
            << "/\n";
  return kExitOk;
}

}  // namespace

int study_command(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kStudyUsage;
    return kExitUsage;
  }
  const std::string kind = argv[1];
  if (kind == "--help" || kind == "-h") {
    std::cout << kStudyUsage;
    return kExitOk;
  }
  if (kind == "sampling") return sampling(argc - 1, argv + 1);
  if (kind == "collision") return collision(argc - 1, argv + 1);
  if (kind == "merge") return merge(argc - 1, argv + 1);
  throw UsageError("unknown study \"" + kind + "\" (sampling, collision or merge)\n\n" + kStudyUsage);
}

}  // namespace regrasp::cli
