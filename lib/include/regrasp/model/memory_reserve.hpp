// A reserve of address space for the way out of an out-of-memory failure. Unwinding from
// std::bad_alloc runs destructors, and some allocate: nlohmann::json destroys a large value with
// a stack of its own (a vector), and a moved-from GMP rational takes a limb for its denominator,
// both where no exception may leave (noexcept) — an allocation failing there ends the process.
// So the first failure of an allocation releases the reserve and then fails (it does not satisfy
// the request from it): the reserve's room is there for the unwinding. The program re-arms it
// once the failed line has been answered (docs/cli.md, "Input limits").
#pragma once

#include <cstddef>

namespace regrasp {

/// The reserve's size: never touched, it costs address space, not resident memory. Enough for
/// destroying a query of 10^6 values in a list (the readers' largest).
inline constexpr std::size_t kMemoryReserveBytes = std::size_t{64} << 20;

/// Allocates the reserve (if none is held) and makes operator new's failures release it before
/// throwing std::bad_alloc (std::set_new_handler). Idempotent; process-wide.
void install_memory_reserve();

/// Frees the reserve if held: the allocation failures of GMP and FLINT (number_allocation.hpp,
/// allocation_failures.hpp) call it before they throw, as operator new's handler does.
void release_memory_reserve();

/// Allocates the reserve again if it was released and there is room (else leaves it released):
/// after an out-of-memory failure has been unwound and answered.
void restore_memory_reserve();

/// malloc, calloc and realloc that never return null: where those fail, the reserve is released
/// and std::bad_alloc thrown, as operator new fails with the handler installed. The number
/// libraries' allocators (number_allocation.hpp for GMP, exact/allocation_failures.hpp for FLINT).
/// On failure realloc leaves the old block as it was: the number that owns it stays intact.
void* malloc_or_throw(std::size_t bytes);
void* calloc_or_throw(std::size_t count, std::size_t size);
void* realloc_or_throw(void* p, std::size_t bytes);

}  // namespace regrasp
