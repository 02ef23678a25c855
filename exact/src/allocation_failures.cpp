#include "regrasp/exact/allocation_failures.hpp"

#include <flint/flint.h>

#include <cstdlib>
#include <new>

#include "regrasp/model/number_allocation.hpp"

namespace regrasp::exact {

namespace {

// FLINT checks for null and aborts ("Unable to allocate memory"): these never return it.
void* allocate(std::size_t bytes) {
  void* p = std::malloc(bytes);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* allocate_zeroed(std::size_t count, std::size_t size) {
  void* p = std::calloc(count, size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void* reallocate(void* p, std::size_t bytes) {
  void* q = std::realloc(p, bytes);
  if (q == nullptr) throw std::bad_alloc();
  return q;
}

void release(void* p) { std::free(p); }

}  // namespace

void route_allocation_failures() {
  route_gmp_allocation_failures();
  __flint_set_memory_functions(allocate, allocate_zeroed, reallocate, release);
}

}  // namespace regrasp::exact
