#include "regrasp/io/problem_cache.hpp"

#include <malloc.h>

#include <algorithm>

namespace regrasp {

std::size_t ProblemCache::heap_bytes() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

ProblemCache::Entry& ProblemCache::find_or_build(const std::string& key, const std::function<BoundProblem()>& build) {
  if (auto it = index_.find(key); it != index_.end()) {
    order_.splice(order_.begin(), order_, it->second);
    return it->second->entry;
  }
  if (transient_ && transient_->key == key) return transient_->entry;
  transient_.reset();
  const std::size_t before = heap_bytes();
  auto kept = std::make_unique<Kept>(Kept{key, Entry{build(), 0, 0}});
  const std::size_t after = heap_bytes();
  // The key is held twice (list and index); the heap's growth counts the problem.
  kept->entry.bytes = std::max(after > before ? after - before : 0, 2 * key.size());
  if (kept->entry.bytes > limit_) {
    transient_ = std::move(kept);
    return transient_->entry;
  }
  order_.push_front(std::move(*kept));
  index_.emplace(key, order_.begin());
  bytes_ += order_.front().entry.bytes;
  make_room(&order_.front().entry);
  return order_.front().entry;
}

void ProblemCache::grew(Entry& entry, unsigned kind, std::ptrdiff_t bytes) {
  entry.measured |= kind;
  if (bytes <= 0) return;
  entry.bytes += static_cast<std::size_t>(bytes);
  if (transient_ && &transient_->entry == &entry) return;
  bytes_ += static_cast<std::size_t>(bytes);
  make_room(&entry);
  if (bytes_ > limit_ && &order_.front().entry == &entry) {
    // Alone over the limit (make_room left only the entry in use).
    index_.erase(order_.front().key);
    order_.pop_front();
    bytes_ = 0;
  }
}

void ProblemCache::make_room(const Entry* keep) {
  while (bytes_ > limit_ && order_.size() > 1) {
    auto last = std::prev(order_.end());
    if (&last->entry == keep) last = std::prev(last);
    bytes_ -= last->entry.bytes;
    index_.erase(last->key);
    order_.erase(last);
  }
}

void ProblemCache::clear() {
  index_.clear();
  order_.clear();
  transient_.reset();
  bytes_ = 0;
}

}  // namespace regrasp
