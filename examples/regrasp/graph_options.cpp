#include "graph_options.hpp"

#include <cstdio>
#include <sstream>

#include "regrasp/model/input_error.hpp"

namespace regrasp::cli {

void add_graph_options(po::options_description& options) {
  // clang-format off
  options.add_options()
    ("grasps", po::value<int>()->default_value(50), "number of valid random grasps (graph vertices)")
    ("interpolation", po::value<std::string>()->default_value("shortest"), "finger travel: shortest or direct")
    ("mapping", po::value<std::string>()->default_value("thesis"), "finger mapping: thesis (chosen per method) or given")
    ("threads", po::value<int>()->default_value(0), "worker threads (0: all cores); output is the same for any count")
    ("max-attempts", po::value<std::int64_t>()->default_value(1000000), "give up after this many random draws");
  // clang-format on
  add_seed_option(options);
}

RandomGraphSpec graph_spec_from_options(const po::variables_map& vm) {
  RandomGraphSpec s;
  s.grasps = vm["grasps"].as<int>();
  // 5000 grasps already make 12.5 million pairs; more would exhaust memory before time.
  if (s.grasps < 1 || s.grasps > 5000) throw UsageError("--grasps: must be between 1 and 5000");
  s.seed = seed_option(vm);
  s.max_attempts = vm["max-attempts"].as<std::int64_t>();
  if (s.max_attempts < 1) throw UsageError("--max-attempts: must be at least 1");
  s.options.threads = thread_count_option(vm);
  try {
    s.options.interpolation = parse_interpolation(vm["interpolation"].as<std::string>(), "--interpolation");
    s.options.mapping = parse_mapping_rule(vm["mapping"].as<std::string>(), "--mapping");
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return s;
}

}  // namespace regrasp::cli
