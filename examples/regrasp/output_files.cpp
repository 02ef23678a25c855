#include "output_files.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>

#include "cli_common.hpp"

namespace regrasp::cli {
namespace {

namespace fs = std::filesystem;

std::string reason() { return errno ? std::string(std::strerror(errno)) : std::string("write error"); }

// Where a target's bytes go: the file itself (a link followed), and how.
struct Destination {
  fs::path shown;                 // the path as given, for messages
  fs::path real;                  // a symbolic link followed
  bool direct = false;            // not a regular file: written to, never replaced
  std::optional<fs::perms> mode;  // an existing regular file's, kept
  fs::path temporary;             // beside `real`, while the set is written
};

Destination destination(const fs::path& target) {
  Destination d;
  d.shown = d.real = target;
  std::error_code ec;  // a target that does not exist yet is no error
  // Links followed one by one (a dangling one too: the file is made where it points).
  for (int hops = 0; fs::is_symlink(fs::symlink_status(d.real, ec)); ++hops) {
    if (hops == 40) throw UsageError("cannot write " + target.string() + ": " + std::strerror(ELOOP));
    const fs::path to = fs::read_symlink(d.real, ec);
    if (ec) throw UsageError("cannot write " + target.string() + ": " + ec.message());
    d.real = to.is_absolute() ? to : d.real.parent_path() / to;
  }
  const fs::file_status s = fs::status(d.real, ec);
  if (fs::is_directory(s)) throw UsageError("cannot write " + target.string() + ": it is a directory");
  if (fs::exists(s)) {
    if (fs::is_regular_file(s))
      d.mode = s.permissions();
    else
      d.direct = true;
  }
  return d;
}

bool write_all(const fs::path& file, const std::string& content, std::ios::openmode mode) {
  errno = 0;
  std::ofstream out(file, mode);
  if (!out) return false;
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  out.flush();
  return static_cast<bool>(out);
}

// The set written once locked and with the signals held: every regular target in full beside
// itself first, then the renames (write_files_atomically).
void write_locked_set(std::vector<Destination>& set, const std::vector<std::pair<fs::path, std::string>>& files) {
  auto remove_temporaries = [&] {
    std::error_code ec;
    for (const Destination& d : set)
      if (!d.temporary.empty()) fs::remove(d.temporary, ec);
  };
  for (std::size_t k = 0; k < set.size(); ++k) {
    Destination& d = set[k];
    if (d.direct) continue;
    std::string hidden = ".";
    hidden += d.real.filename().string();
    hidden += ".tmp";
    hidden += std::to_string(::getpid());
    d.temporary = d.real.parent_path() / hidden;
    if (!write_all(d.temporary, files[k].second, std::ios::binary | std::ios::trunc)) {
      const std::string why = reason();
      remove_temporaries();
      throw UsageError("cannot write " + d.shown.string() + ": " + why);
    }
    std::error_code ec;
    if (d.mode) fs::permissions(d.temporary, *d.mode, ec);
  }
  // Then into place: renames within one directory, which do not fail for want of space.
  for (std::size_t k = 0; k < set.size(); ++k) {
    Destination& d = set[k];
    if (d.direct) {
      if (!write_all(d.real, files[k].second, std::ios::binary)) {
        const std::string why = reason();
        remove_temporaries();
        throw UsageError("cannot write " + d.shown.string() + ": " + why);
      }
      continue;
    }
    std::error_code ec;
    fs::rename(d.temporary, d.real, ec);
    if (ec) {
      remove_temporaries();
      throw UsageError("cannot write " + d.shown.string() + ": " + ec.message());
    }
    d.temporary.clear();
  }
}

}  // namespace

void check_output_file(const fs::path& file, const std::string& option) {
  const Destination d = destination(file);
  if (d.direct) return;
  const fs::path dir = d.real.has_parent_path() ? d.real.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw UsageError(option + ": cannot write " + file.string() + ": " + dir.string() + " is not a directory");
  if (::access(dir.c_str(), W_OK) != 0)
    throw UsageError(option + ": cannot write " + file.string() + ": " + std::strerror(errno));
}

void prepare_output_directory(const fs::path& dir, const std::string& option) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UsageError(option + ": cannot create " + dir.string() + ": " + ec.message());
  if (!fs::is_directory(dir, ec)) throw UsageError(option + ": " + dir.string() + " is not a directory");
  if (::access(dir.c_str(), W_OK) != 0)
    throw UsageError(option + ": cannot write into " + dir.string() + ": " + std::strerror(errno));
}

namespace {

// The signals that end a run (Ctrl-C, kill, a closed terminal) held back while a set of files is
// written: one arriving then takes effect once the set is whole and its temporaries are gone.
class HeldSignals {
 public:
  HeldSignals() {
    sigset_t held;
    sigemptyset(&held);
    for (const int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&held, s);
    pthread_sigmask(SIG_BLOCK, &held, &previous_);
  }
  ~HeldSignals() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  HeldSignals(const HeldSignals&) = delete;
  HeldSignals& operator=(const HeldSignals&) = delete;

 private:
  sigset_t previous_;
};

// An exclusive lock on each directory the set is written into (flock on the directory itself:
// no lock file is left behind), so that two runs into one --out write their sets one after the
// other, never interleaved. Released when destroyed.
class DirectoryLocks {
 public:
  explicit DirectoryLocks(std::vector<fs::path> dirs) {
    std::sort(dirs.begin(), dirs.end());  // one order for every run: no deadlock
    dirs.erase(std::unique(dirs.begin(), dirs.end()), dirs.end());
    for (const fs::path& dir : dirs) {
      const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (fd < 0) continue;  // the rename will say what is wrong with it
      while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {}
      fds_.push_back(fd);
    }
  }
  ~DirectoryLocks() {
    for (const int fd : fds_) ::close(fd);
  }
  DirectoryLocks(const DirectoryLocks&) = delete;
  DirectoryLocks& operator=(const DirectoryLocks&) = delete;

 private:
  std::vector<int> fds_;
};

}  // namespace

void write_files_atomically(const std::vector<std::pair<fs::path, std::string>>& files) {
  std::vector<Destination> set;
  for (const auto& [target, content] : files) set.push_back(destination(target));
  // A set is swapped in whole: a device or FIFO among several targets could be half written.
  if (set.size() > 1)
    for (const Destination& d : set)
      if (d.direct)
        throw UsageError("cannot write " + d.shown.string() +
                         ": it is not a regular file (a device or a FIFO), and it is one of a set of files written "
                         "whole; choose another place for them");
  std::vector<fs::path> dirs;
  for (const Destination& d : set) dirs.push_back(d.real.has_parent_path() ? d.real.parent_path() : fs::path("."));
  const DirectoryLocks locked(dirs);
  const HeldSignals held;
  write_locked_set(set, files);
}

}  // namespace regrasp::cli
