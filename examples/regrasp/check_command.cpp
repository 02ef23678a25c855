// `regrasp check`: the oracle. One JSON query per line in, one JSON answer per line out.
#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "regrasp/io/oracle.hpp"
#include "regrasp/model/input_error.hpp"

namespace regrasp::cli {
namespace {

using nlohmann::json;

bool blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

int check_command(int argc, char** argv) {
  po::options_description options("check options");
  add_backend_options(options);
  options.add_options()("input", po::value<std::string>()->default_value("-"), "JSON-lines file of queries ('-': stdin)");
  po::positional_options_description positional;
  positional.add("input", 1);
  auto vm = parse_subcommand(
      argc, argv, options, "regrasp check [options] [FILE]",
      "Answers one JSON query per input line with one JSON line, in order (blank lines are skipped).\n"
      "A query: {\"id\", \"polygon\" ([[x,y],...] or \"P1\"), \"radius\" (r or {\"factor\": K}),\n"
      "  \"query\": \"grasp\", \"grasp\": [s1,s2,s3,s4]}  or\n"
      "  \"query\": \"regrasp\", \"method\": \"parallel\"|\"sequential\", \"from\", \"to\",\n"
      "  optional \"order\" [i,j,k,l], \"mapping\" (\"given\"|\"thesis\"), \"interpolation\" (\"shortest\"|\"direct\")}.\n"
      "A finger may be an exact contact, {\"edge\": i, \"lambda\": l} or {\"vertex\": j, \"direction\": [dx, dy]}\n"
      "  (in a regrasp all eight, each finger standing or moving within one edge).\n"
      "Numbers may be exact strings (\"1/3\", \"0.1\"). A line that cannot be decided is answered with\n"
      "{\"id\", \"error\"}. Exit status: 0 every line answered, 1 some line was an error, 2 usage or\n"
      "unreadable input.",
      &positional);
  if (!vm) return kExitOk;
  const auto backend = backend_from_options(*vm);
  const std::string input = (*vm)["input"].as<std::string>();
  std::ifstream file;
  if (input != "-") {
    file.open(input);
    if (!file) throw UsageError("cannot read " + input);
  }
  std::istream& in = input == "-" ? std::cin : file;
  Oracle oracle(*backend);
  int status = kExitOk;
  std::string line;
  std::int64_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (blank(line)) continue;
    json out;
    json q;
    try {
      try {
        q = json::parse(line);
      } catch (const json::exception& e) {
        throw InputError("line " + std::to_string(number) + ": not valid JSON: " + e.what());
      }
      out = oracle.answer(q);
    } catch (const json::exception& e) {
      out = {{"id", q.is_object() && q.contains("id") ? q["id"] : json()}, {"error", std::string("malformed query: ") + e.what()}};
      status = kExitInvalidInput;
    } catch (const InputError& e) {
      json id = q.is_object() && q.contains("id") ? q["id"] : json();
      out = {{"id", id}, {"error", e.what()}};
      status = kExitInvalidInput;
    }
    std::cout << out.dump() << '\n';
  }
  if (in.bad()) throw UsageError("error reading " + input);
  std::cout.flush();
  return status;
}

}  // namespace regrasp::cli
