#include "regrasp/model/number_allocation.hpp"

#include "regrasp/model/memory_reserve.hpp"

#include <gmp.h>

#include <cstdlib>
#include <new>

namespace regrasp {

namespace {

// As operator new fails (memory_reserve.hpp): the reserve released for the unwinding, then throw.
[[noreturn]] void fail() {
  release_memory_reserve();
  throw std::bad_alloc();
}

void* allocate(std::size_t bytes) {
  void* p = std::malloc(bytes);
  if (p == nullptr) fail();
  return p;
}

void* reallocate(void* p, std::size_t /*old_bytes*/, std::size_t bytes) {
  // On failure realloc leaves the old block as it was: the number that owns it stays intact.
  void* q = std::realloc(p, bytes);
  if (q == nullptr) fail();
  return q;
}

void release(void* p, std::size_t /*bytes*/) { std::free(p); }

}  // namespace

void route_gmp_allocation_failures() { mp_set_memory_functions(allocate, reallocate, release); }

}  // namespace regrasp
