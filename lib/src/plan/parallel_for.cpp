#include "regrasp/plan/parallel_for.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace regrasp {

int resolve_thread_count(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallel_for(std::int64_t total, int threads, const std::function<void(std::int64_t)>& body,
                  const std::function<void(std::int64_t, std::int64_t)>& progress, std::int64_t chunk) {
  chunk = std::max<std::int64_t>(1, chunk);
  std::atomic<std::int64_t> next{0}, done{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::atomic<bool> failed{false};
  auto work = [&](bool report) {
    try {
      while (!failed) {
        const std::int64_t begin = next.fetch_add(chunk);
        if (begin >= total) return;
        const std::int64_t end = std::min(total, begin + chunk);
        for (std::int64_t k = begin; k < end; ++k) body(k);
        done.fetch_add(end - begin);
        if (report && progress) progress(done.load(), total);
      }
    } catch (...) {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      failed = true;
    }
  };
  const int n = static_cast<int>(
      std::min<std::int64_t>(resolve_thread_count(threads), std::max<std::int64_t>(1, (total + chunk - 1) / chunk)));
  {
    std::vector<std::jthread> pool;
    // A thread the system will not create leaves its share to the others (the results do not
    // depend on the count).
    try {
      for (int t = 1; t < n; ++t) pool.emplace_back(work, false);
    } catch (const std::system_error&) {}
    work(true);
  }
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(total, total);
}

}  // namespace regrasp
