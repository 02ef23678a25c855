#include "regrasp/model/number_allocation.hpp"

#include "regrasp/model/memory_reserve.hpp"

#include <gmp.h>

#include <cstdlib>
#include <new>

// GMP's own allocators (exported by libgmp, declared in its internal gmp-impl.h): the ones that
// print "GNU MP: Cannot allocate memory" and abort.
extern "C" void* __gmp_default_allocate(std::size_t);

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

bool route_gmp_allocation_failures() {
  void* (*current)(std::size_t) = nullptr;
  mp_get_memory_functions(&current, nullptr, nullptr);
  // Another library's allocators (gmpy2's, say, in a Python process) own the blocks GMP holds
  // now: replacing them would free those blocks with the wrong function. Only GMP's defaults,
  // which abort, are replaced.
  if (current != __gmp_default_allocate && current != allocate) return false;
  mp_set_memory_functions(allocate, reallocate, release);
  return true;
}

}  // namespace regrasp
