#include "regrasp/model/memory_reserve.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace regrasp {

namespace {

std::atomic<void*> reserve{nullptr};
std::atomic<bool> installed{false};

// operator new's handler: release the reserve for the unwinding, and fail this request.
[[noreturn]] void out_of_memory() {
  release_memory_reserve();
  throw std::bad_alloc();
}

}  // namespace

void install_memory_reserve() {
  restore_memory_reserve();
  if (!installed.exchange(true)) std::set_new_handler(out_of_memory);
}

void release_memory_reserve() { std::free(reserve.exchange(nullptr)); }

namespace {

template <class Allocation>
void* or_throw(Allocation&& allocate) {
  void* p = allocate();
  if (p == nullptr) out_of_memory();
  return p;
}

}  // namespace

void* malloc_or_throw(std::size_t bytes) {
  return or_throw([&] { return std::malloc(bytes); });
}
void* calloc_or_throw(std::size_t count, std::size_t size) {
  return or_throw([&] { return std::calloc(count, size); });
}
void* realloc_or_throw(void* p, std::size_t bytes) {
  return or_throw([&] { return std::realloc(p, bytes); });
}

void restore_memory_reserve() {
  if (reserve.load() != nullptr) return;
  void* block = std::malloc(kMemoryReserveBytes);
  if (block == nullptr) return;
  void* expected = nullptr;
  if (!reserve.compare_exchange_strong(expected, block)) std::free(block);  // another thread's won
}

}  // namespace regrasp
