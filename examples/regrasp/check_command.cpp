// `regrasp check`: the oracle. One JSON query per line in, one JSON answer per line out.
// Every line is answered, in order, and each answer is written out before the next line is
// read, so that a later failure (or a kill) never loses an answer already given; with
// --threads N, lines are read ahead and answered by N oracles, each answer written as soon as it
// and every one before it are done (ordered_answers.hpp).
#include "cli_common.hpp"
#include "commands.hpp"
#include "query_lines.hpp"
#include "regrasp/io/oracle.hpp"

namespace regrasp::cli {

int check_command(int argc, char** argv) {
  po::options_description options("check options");
  add_backend_options(options);
  add_line_options(options);
  add_oracle_limit_options(options);
  add_thread_option(options);
  // clang-format off
  options.add_options()
    ("sd", po::value<std::string>()->default_value("0.1"), "sampled backend: largest sample distance of motions (move queries, regrasps among obstacles)");
  // clang-format on
  po::positional_options_description positional;
  positional.add("input", 1);
  auto vm = parse_subcommand(
      argc, argv, options, "regrasp check [options] [FILE]",
      "Answers one JSON query per input line with one JSON line, in order (blank lines are skipped).\n"
      "A query: {\"id\", \"polygon\" ([[x,y],...], {\"vertices\": [[x,y],...]} or \"P1\"), \"radius\" (r or "
      "{\"factor\": K}),\n"
      "  \"query\": \"grasp\", \"grasp\": [s1,s2,s3,s4]}  or\n"
      "  \"query\": \"regrasp\", \"method\": \"parallel\"|\"sequential\", \"from\", \"to\",\n"
      "  optional \"order\" [i,j,k,l], \"mapping\" (\"given\"|\"thesis\"), \"interpolation\" "
      "(\"shortest\"|\"direct\"),\n"
      "  and among obstacles \"environment\" (a built-in name or {\"bounds\", \"obstacles\"}) with \"placement\" "
      "[x,y,theta]}  or\n"
      "  \"query\": \"move\", \"grasp\", \"environment\", \"from\" and \"to\" [x,y,theta], optional \"rotation\"\n"
      "  (\"direct\"|\"shortest\")}: is the body collision-free for every t (exact) or at the sd samples (sampled)?\n"
      "A finger may be an exact contact, {\"edge\": i, \"lambda\": l} or {\"vertex\": j, \"direction\": [dx, dy]}\n"
      "  (in a regrasp all eight, each finger standing or going the shorter way round, past vertices too).\n"
      "\"quality\": true on a grasp or regrasp query adds its certified grasp quality: Ferrari-Canny's epsilon,\n"
      "  of a regrasp the least over its motion and where (exact backend; docs/model.md section 15).\n"
      "Numbers may be exact strings (\"1/3\", \"0.1\"). A line that cannot be decided is answered with\n"
      "{\"id\", \"error\": \"line N: ...\"}: bad JSON, invalid UTF-8, a NUL byte, a key given twice, nesting\n"
      "deeper than 64, a line longer than --max-line-bytes, a number longer than --max-digits. Exit status: 0 every "
      "line answered, 1 some line\n"
      "was an error, 2 usage error, unreadable input or unwritable output.",
      &positional);
  if (!vm) return kExitOk;
  const auto backend = backend_from_options(*vm);
  const double sd = parse_finite((*vm)["sd"].as<std::string>(), "--sd");
  if (!(sd > 0)) throw UsageError("--sd: must be a positive finite number");
  return answer_oracle_lines(*vm, *backend, sd, &Oracle::answer_line);
}

}  // namespace regrasp::cli
