// `regrasp explain`: one state's quantities, for a person whose own code disagrees with the
// oracle (docs/cli.md). The same query lines as `check`, answered with what the verdict rests on.
#include "cli_common.hpp"
#include "commands.hpp"
#include "query_lines.hpp"
#include "regrasp/io/oracle.hpp"

namespace regrasp::cli {

int explain_command(int argc, char** argv) {
  po::options_description options("explain options");
  add_backend_options(options);
  add_line_options(options);
  add_oracle_limit_options(options);
  add_thread_option(options);
  po::positional_options_description positional;
  positional.add("input", 1);
  auto vm = parse_subcommand(
      argc, argv, options, "regrasp explain [options] [FILE]",
      "Explains one JSON query per input line with one JSON line, in order: the query lines of `check`\n"
      "(\"grasp\", or \"regrasp\" with the instant \"t\" in [0, 1] and, for a sequential regrasp in an \"order\",\n"
      "its \"stage\" 0-3; without \"t\", an invalid regrasp at its witness's instant, so that a scorecard's\n"
      "line is taken as it is). The answer gives r and L, each finger's feature, parameter, contact, unit inward\n"
      "normal, centre and wrench, the four cofactors and the six margins |c_i - c_j| - 2r, each in double\n"
      "and (exact backend) as a certified enclosure, the mapping's 24 candidates with the chosen one, and\n"
      "the query's own answer as `check` gives it (its witness for an invalid regrasp).\n"
      "Exit status: 0 every line explained, 1 some line was an error, 2 usage error, unreadable input\n"
      "or unwritable output.",
      &positional);
  if (!vm) return kExitOk;
  const auto backend = backend_from_options(*vm);
  return answer_oracle_lines(*vm, *backend, 0.1, &Oracle::explain_line);
}

}  // namespace regrasp::cli
