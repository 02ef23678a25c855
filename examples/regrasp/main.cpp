// The `regrasp` program: subcommands over the library (docs/cli.md).
#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "regrasp/exact/allocation_failures.hpp"
#include "regrasp/io/program_version.hpp"
#include "regrasp/model/input_error.hpp"

namespace {

constexpr const char* kUsage =
    "usage: regrasp <command> [options]   (regrasp <command> --help for each; regrasp --version)\n\n"
    "commands:\n"
    "  check      the oracle: JSON-lines queries in, one verdict per line out\n"
    "  explain    what a verdict rests on: one state's quantities, in double and certified\n"
    "  conformance  generate: a graded suite of hard cases with the oracle's answers;\n"
    "             score: another program's answers to it, per category\n"
    "  graph      build one grasp graph and print its statistics\n"
    "  draw       an SVG of a polygon, its offset boundary, a grasp and a regrasp\n"
    "  reproduce  the thesis's Tables 3.1-3.3 and 4.1-4.5 beside this project's numbers, both backends\n"
    "  study      sampling: what the thesis's sampling misses, against the exact oracle;\n"
    "             merge: combine the shards of a study\n"
    "  roadmap    roadmaps among obstacles with the eight connection methods (thesis chapter 4)\n"
    "  plan       a path from a start to a goal (placement and grasp) over a roadmap, JSON and SVG\n\n"
    "exit status: 0 ok, 1 some input failed validation, 2 usage error, unreadable input or unwritable output,\n"
    "             3 internal error (out of memory, or a bug: please report it)\n";

// The command as messages name it: "study sampling" rather than "study".
std::string command_name(const std::string& command, int argc, char** argv) {
  if (command == "study" && argc > 2 && argv[2][0] != '-') return command + " " + argv[2];
  return command;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace regrasp::cli;
  if (argc < 2) {
    std::cerr << kUsage;
    return kExitUsage;
  }
  // A file-size limit makes a write fail (EFBIG) instead of killing the process, so that a
  // command can clean up and say what happened.
  std::signal(SIGXFSZ, SIG_IGN);
  // Memory exhausted inside GMP, MPFR or Arb is std::bad_alloc, one line's error, not an abort.
  regrasp::exact::route_allocation_failures();
  const std::string command = argv[1];
  if (command == "--version" || command == "--help" || command == "-h" || command == "help") {
    std::cout << (command == "--version" ? regrasp::program_text() + '\n' : std::string(kUsage)) << std::flush;
    if (std::cout) return kExitOk;
    std::cerr << "regrasp: cannot write the output: " << std::strerror(errno ? errno : EIO) << '\n';
    return kExitUsage;
  }
  try {
    int (*const run)(int, char**) = command == "check"         ? check_command
                                    : command == "explain"     ? explain_command
                                    : command == "conformance" ? conformance_command
                                    : command == "graph"       ? graph_command
                                    : command == "draw"        ? draw_command
                                    : command == "reproduce"   ? reproduce_command
                                    : command == "study"       ? study_command
                                    : command == "roadmap"     ? roadmap_command
                                    : command == "plan"        ? plan_command
                                                               : nullptr;
    if (run) {
      const int status = run(argc - 1, argv + 1);
      // What a command printed must have reached its reader: a full disk or a closed pipe is
      // an error, not a success.
      std::cout.flush();
      if (!std::cout) throw UsageError("cannot write the output: " + std::string(std::strerror(errno ? errno : EIO)));
      return status;
    }
    std::cerr << "regrasp: unknown command \"" << command << "\"\n\n" << kUsage;
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "regrasp " << command_name(command, argc, argv) << ": " << e.what() << '\n';
    return kExitUsage;
  } catch (const regrasp::InputError& e) {
    std::cerr << "regrasp " << command_name(command, argc, argv) << ": " << e.what() << '\n';
    return kExitInvalidInput;
  } catch (const std::filesystem::filesystem_error& e) {
    // A path that cannot be used (a loop of symlinks, a name too long, no permission).
    std::cerr << "regrasp " << command_name(command, argc, argv) << ": " << e.path1().string() << ": "
              << e.code().message() << '\n';
    return kExitUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "regrasp " << command_name(command, argc, argv) << ": out of memory\n";
    return kExitInternal;
  } catch (const std::exception& e) {
    std::cerr << "regrasp " << command_name(command, argc, argv) << ": internal error: " << e.what() << '\n';
    return kExitInternal;
  }
}
