#include "regrasp/exact/allocation_failures.hpp"

#include <flint/flint.h>

#include <cstdlib>

#include "regrasp/model/memory_reserve.hpp"
#include "regrasp/model/number_allocation.hpp"

namespace regrasp::exact {

namespace {

void release(void* p) { std::free(p); }

}  // namespace

void route_allocation_failures() {
  install_memory_reserve();
  route_gmp_allocation_failures();
  // FLINT checks for null and aborts ("Unable to allocate memory"): these never return it.
  __flint_set_memory_functions(malloc_or_throw, calloc_or_throw, realloc_or_throw, release);
}

}  // namespace regrasp::exact
