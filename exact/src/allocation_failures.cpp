#include "regrasp/exact/allocation_failures.hpp"

#include <flint/flint.h>

#include <cstdlib>
#include <new>

#include "regrasp/model/memory_reserve.hpp"
#include "regrasp/model/number_allocation.hpp"

namespace regrasp::exact {

namespace {

// FLINT checks for null and aborts ("Unable to allocate memory"): these never return it, but
// fail as operator new does (memory_reserve.hpp).
[[noreturn]] void fail() {
  release_memory_reserve();
  throw std::bad_alloc();
}

void* allocate(std::size_t bytes) {
  void* p = std::malloc(bytes);
  if (p == nullptr) fail();
  return p;
}

void* allocate_zeroed(std::size_t count, std::size_t size) {
  void* p = std::calloc(count, size);
  if (p == nullptr) fail();
  return p;
}

void* reallocate(void* p, std::size_t bytes) {
  void* q = std::realloc(p, bytes);
  if (q == nullptr) fail();
  return q;
}

void release(void* p) { std::free(p); }

}  // namespace

void route_allocation_failures() {
  install_memory_reserve();
  route_gmp_allocation_failures();
  __flint_set_memory_functions(allocate, allocate_zeroed, reallocate, release);
}

}  // namespace regrasp::exact
