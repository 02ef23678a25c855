// The problems an oracle has met, each with its bound checker and motion validator, kept within
// a budget of bytes (docs/cli.md, "Input limits"): a query file usually asks many questions of one
// polygon, and a checker is worth keeping; twenty polygons of 10^5 vertices are not.
#pragma once

#include <cstddef>
#include <functional>
#include <list>
#include <memory>
#include <string>
#include <unordered_map>

#include "regrasp/decide/checker.hpp"
#include "regrasp/decide/motion_validator.hpp"
#include "regrasp/model/problem.hpp"

namespace regrasp {

/// A problem with the checker bound to it and that checker's motion validator.
struct BoundProblem {
  std::unique_ptr<Problem> problem;
  std::unique_ptr<Checker> checker;          // bound to *problem
  std::unique_ptr<MotionValidator> motions;  // the checker's
};

/// Bound problems by key, least recently used dropped first while their bytes exceed the limit.
/// A problem's bytes are the heap's growth while it is built and while it answers its first
/// query of each kind (a checker builds some parts when first asked; glibc's mallinfo2, so
/// approximate, and never counted below the key's own size). A problem larger than the limit
/// alone is answered and dropped. Not thread-safe.
class ProblemCache {
 public:
  /// A kept problem, and the kinds of query (bits the caller chooses) already measured.
  struct Entry {
    BoundProblem bound;
    std::size_t bytes = 0;
    unsigned measured = 0;
  };

  explicit ProblemCache(std::size_t byte_limit) : limit_(byte_limit) {}

  /// The problem kept under `key`, or `build()`'s, measured and kept if it fits.
  Entry& find_or_build(const std::string& key, const std::function<BoundProblem()>& build);
  /// `entry` (from find_or_build) grew by `bytes` answering its first query of kind `kind`;
  /// others are dropped to make room, and `entry` itself if it no longer fits. Invalidates
  /// `entry`'s reference when it is dropped.
  void grew(Entry& entry, unsigned kind, std::ptrdiff_t bytes);
  /// Everything dropped (after running out of memory, say).
  void clear();

  std::size_t bytes() const { return bytes_; }
  std::size_t size() const { return order_.size(); }
  std::size_t byte_limit() const { return limit_; }

  /// The bytes the heap holds now (glibc's mallinfo2: blocks in use, mapped ones included).
  static std::size_t heap_bytes();

 private:
  struct Kept {
    std::string key;
    Entry entry;
  };
  // Drops the least recently used problems but `keep` while the bytes exceed the limit.
  void make_room(const Entry* keep);

  std::size_t limit_;
  std::size_t bytes_ = 0;
  std::list<Kept> order_;  // most recently used first
  std::unordered_map<std::string, std::list<Kept>::iterator> index_;
  std::unique_ptr<Kept> transient_;  // the last problem too large to keep, while it answers
};

}  // namespace regrasp
