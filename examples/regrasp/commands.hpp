// The subcommands of `regrasp`; each returns the process exit status.
#pragma once

namespace regrasp::cli {

int check_command(int argc, char** argv);
int explain_command(int argc, char** argv);
int conformance_command(int argc, char** argv);
int graph_command(int argc, char** argv);
int draw_command(int argc, char** argv);
int reproduce_command(int argc, char** argv);
int study_command(int argc, char** argv);
int roadmap_command(int argc, char** argv);
int plan_command(int argc, char** argv);

}  // namespace regrasp::cli
