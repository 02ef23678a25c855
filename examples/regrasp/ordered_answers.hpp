// Lines answered by several worker threads and written in input order (`check --threads N`,
// docs/cli.md, "Answering in threads"): each worker has a responder of its own (an oracle keeps
// the problems it has met and is not shared), and each answer is written and flushed as soon as
// it and every answer before it are done. At most a window of lines is read ahead of the answers
// written, so memory stays bounded on an endless input.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "regrasp/io/json_lines.hpp"

namespace regrasp::cli {

/// What a line is answered with (query_lines.hpp).
using LineResponder = std::function<LineAnswer(std::string_view line, std::int64_t number)>;
/// A worker's responder, made in the worker's thread before it answers anything.
using ResponderFactory = std::function<LineResponder()>;

class OrderedAnswers {
 public:
  /// `threads` workers (at least 1), each answering with make_responder()'s responder; answers
  /// go to `out`, one line each, flushed. `window`: lines read but not yet written, at most.
  OrderedAnswers(int threads, const ResponderFactory& make_responder, std::ostream& out, std::size_t window);
  /// Stops the workers (the lines not yet answered are dropped): for a failure of the reader.
  ~OrderedAnswers();
  OrderedAnswers(const OrderedAnswers&) = delete;
  OrderedAnswers& operator=(const OrderedAnswers&) = delete;

  /// Line `number` to answer (waits while the window is full); `error` answers it with that
  /// message instead of the responder (a line too long to keep).
  void add(std::string line, std::int64_t number, std::optional<std::string> error = std::nullopt);
  /// Waits for every answer to be written. Exit status: 0 every line answered, 1 some line was
  /// an error; UsageError when the answers could not be written, a worker's failure rethrown.
  int finish();

 private:
  struct Job {
    std::size_t sequence;
    std::int64_t number;
    std::string line;
    std::optional<std::string> error;
  };
  void work(const ResponderFactory& make_responder);
  // Called holding `lock`: writes the answers that are next in order, unless another worker is.
  void write_ready(std::unique_lock<std::mutex>& lock);
  void stop(std::exception_ptr failure);

  std::ostream& out_;
  const std::size_t window_;
  std::mutex mutex_;
  std::condition_variable work_ready_, room_;
  std::deque<Job> jobs_;
  std::map<std::size_t, LineAnswer> done_;
  std::size_t added_ = 0, written_ = 0;
  bool ended_ = false, any_error_ = false, writing_ = false;
  std::exception_ptr failure_;
  std::vector<std::thread> workers_;
};

}  // namespace regrasp::cli
