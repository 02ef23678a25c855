// Out of memory inside every number library the exact backend uses — GMP, MPFR, and FLINT with
// Arb — as std::bad_alloc rather than a message and abort() (number_allocation.hpp says why).
#pragma once

namespace regrasp::exact {

/// install_memory_reserve() (memory_reserve.hpp: room for unwinding), route_gmp_allocation_failures(), and FLINT's
/// allocation functions (Arb's balls and FLINT's integers) made malloc/calloc/realloc/free that throw std::bad_alloc
/// where those return null. Process-wide and idempotent: `regrasp` and the Python module call it once at start.
void route_allocation_failures();

}  // namespace regrasp::exact
