#include "ordered_answers.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include "cli_common.hpp"

namespace regrasp::cli {

OrderedAnswers::OrderedAnswers(int threads, const ResponderFactory& make_responder, std::ostream& out,
                               std::size_t window)
    : out_(out), window_(std::max<std::size_t>(window, 1)) {
  workers_.reserve(static_cast<std::size_t>(threads));
  for (int k = 0; k < threads; ++k) {
    try {
      workers_.emplace_back([this, make_responder] { work(make_responder); });
    } catch (const std::system_error&) {
      // A thread the system refuses leaves its share to the others (docs/cli.md, "Exit statuses").
      if (workers_.empty()) throw;
      break;
    }
  }
}

OrderedAnswers::~OrderedAnswers() {
  {
    const std::lock_guard lock(mutex_);
    ended_ = true;
    jobs_.clear();
  }
  work_ready_.notify_all();
  for (std::thread& t : workers_)
    if (t.joinable()) t.join();
}

void OrderedAnswers::add(std::string line, std::int64_t number, std::optional<std::string> error) {
  std::unique_lock lock(mutex_);
  room_.wait(lock, [&] { return added_ - written_ < window_ || failure_; });
  if (failure_) std::rethrow_exception(failure_);
  jobs_.push_back({added_++, number, std::move(line), std::move(error)});
  lock.unlock();
  work_ready_.notify_one();
}

int OrderedAnswers::finish() {
  std::unique_lock lock(mutex_);
  ended_ = true;
  work_ready_.notify_all();
  room_.wait(lock, [&] { return written_ == added_ || failure_; });
  lock.unlock();
  for (std::thread& t : workers_) t.join();
  if (failure_) std::rethrow_exception(failure_);
  return any_error_ ? kExitInvalidInput : kExitOk;
}

void OrderedAnswers::work(const ResponderFactory& make_responder) {
  try {
    const LineResponder respond = make_responder();
    for (;;) {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [&] { return !jobs_.empty() || ended_ || failure_; });
      if (jobs_.empty() || failure_) return;
      Job job = std::move(jobs_.front());
      jobs_.pop_front();
      lock.unlock();
      LineAnswer answer = job.error ? line_error(job.number, *job.error) : respond(job.line, job.number);
      lock.lock();
      done_.emplace(job.sequence, std::move(answer));
      write_ready(lock);
    }
  } catch (...) {
    stop(std::current_exception());
  }
}

void OrderedAnswers::write_ready(std::unique_lock<std::mutex>& lock) {
  // One worker writes at a time, outside the lock, so that the others hand in answers and take
  // lines meanwhile; what becomes ready while it writes, it writes next.
  if (writing_) return;
  writing_ = true;
  std::vector<LineAnswer> ready;
  for (;;) {
    for (auto it = done_.find(written_); it != done_.end(); it = done_.find(written_ + ready.size())) {
      ready.push_back(std::move(it->second));
      done_.erase(it);
    }
    if (ready.empty()) break;
    lock.unlock();
    for (const LineAnswer& a : ready) out_ << a.text << '\n';
    // One flush for the answers that became ready together: none waits for a later one.
    out_ << std::flush;
    const bool failed = !out_;
    const int error = errno;
    lock.lock();
    for (const LineAnswer& a : ready) any_error_ |= a.error;
    written_ += ready.size();
    ready.clear();
    if (failed) {
      writing_ = false;
      throw UsageError("cannot write the answers: " + std::string(std::strerror(error)));
    }
  }
  writing_ = false;
  // The reader (and finish) is woken once half the window is free, not for every line written:
  // a wake-up per line would cost more than the line.
  if (added_ - written_ <= window_ / 2) room_.notify_all();
}

void OrderedAnswers::stop(std::exception_ptr failure) {
  {
    const std::lock_guard lock(mutex_);
    if (!failure_) failure_ = std::move(failure);
  }
  work_ready_.notify_all();
  room_.notify_all();
}

}  // namespace regrasp::cli
