#include "regrasp/model/number_allocation.hpp"

#include "regrasp/model/memory_reserve.hpp"

#include <gmp.h>

#include <cstdlib>

// GMP's own allocators (exported by libgmp, declared in its internal gmp-impl.h): the ones that
// print "GNU MP: Cannot allocate memory" and abort.
extern "C" void* __gmp_default_allocate(std::size_t);

namespace regrasp {

namespace {

// GMP's signatures, with the old size that realloc and free do not need.
void* reallocate(void* p, std::size_t /*old_bytes*/, std::size_t bytes) { return realloc_or_throw(p, bytes); }
void release(void* p, std::size_t /*bytes*/) { std::free(p); }

}  // namespace

bool route_gmp_allocation_failures() {
  void* (*current)(std::size_t) = nullptr;
  mp_get_memory_functions(&current, nullptr, nullptr);
  // Another library's allocators (gmpy2's, say, in a Python process) own the blocks GMP holds
  // now: replacing them would free those blocks with the wrong function. Only GMP's defaults,
  // which abort, are replaced.
  if (current != __gmp_default_allocate && current != malloc_or_throw) return false;
  mp_set_memory_functions(malloc_or_throw, reallocate, release);
  return true;
}

}  // namespace regrasp
