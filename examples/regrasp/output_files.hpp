// What the program writes, all or nothing: every output is checked before the work that makes
// it starts, and a command that writes several files writes all of them or none (docs/cli.md,
// "Exit statuses").
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace regrasp::cli {

/// That `file` can be written (its directory exists and is writable, and it is not itself a
/// directory); UsageError naming `option` otherwise. Called before the work, so that a typo in
/// an output path does not cost a long run.
void check_output_file(const std::filesystem::path& file, const std::string& option);

/// Creates the output directory `dir` (and its parents) and checks that files can be made in
/// it; UsageError naming `option` otherwise.
void prepare_output_directory(const std::filesystem::path& dir, const std::string& option);

/// Writes every file, or none: each is first written in full to a hidden temporary file beside
/// its target; only when all are written are they renamed into place. A failure (a full disk,
/// a file-size limit) removes the temporary files and leaves the targets as they were; a
/// rewritten file keeps its mode. A target that is a symbolic link is written where it points;
/// a single one that is not a regular file (a FIFO, a device) is written to directly, never
/// replaced, and among several files is refused before anything is written. While the set is
/// written its directories are locked (two runs into one place write one after the other) and
/// SIGINT, SIGTERM, SIGHUP and SIGQUIT are held back, so that no interrupt leaves a mixed set or
/// a temporary file. UsageError naming the file and the reason.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

inline void write_file_atomically(const std::filesystem::path& file, const std::string& content) {
  write_files_atomically({{file, content}});
}

}  // namespace regrasp::cli
