// Memory exhausted inside GMP, MPFR, FLINT and Arb is std::bad_alloc once the routing is in
// (allocation_failures.hpp), and the process goes on: each case runs in a child process under an
// address-space limit (a death test's fork), where the library's default would print and abort.
#include "regrasp/exact/allocation_failures.hpp"
#include "regrasp/model/number_allocation.hpp"
#include "under_sanitizer.hpp"

#include <arb.h>
#include <flint/flint.h>
#include <flint/fmpz.h>
#include <gmp.h>
#include <gtest/gtest.h>
#include <mpfr.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <functional>
#include <new>

namespace regrasp {
namespace {

// In the child: the address space limited to what it holds now and 256 MiB more, the routing
// installed, `run` called; exit 0 when it threw std::bad_alloc and a small number computes after.
[[noreturn]] void exhaust_then_recover(const std::function<void()>& run) {
  exact::route_allocation_failures();
  long pages = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  const rlim_t limit = static_cast<rlim_t>(pages) * static_cast<rlim_t>(sysconf(_SC_PAGESIZE)) + (rlim_t{256} << 20);
  const struct rlimit r { limit, limit };
  if (setrlimit(RLIMIT_AS, &r) != 0) std::_Exit(3);
  try {
    run();
    std::_Exit(1);  // it fitted: the case proves nothing
  } catch (const std::bad_alloc&) {}
  mpz_t x;
  mpz_init(x);
  mpz_ui_pow_ui(x, 3, 1000);
  const bool fine = mpz_sizeinbase(x, 10) == 478;  // 3^1000 has 478 digits
  mpz_clear(x);
  std::_Exit(fine ? 0 : 2);
}

class AllocationFailures : public ::testing::Test {
 protected:
  void SetUp() override {
#ifdef REGRASP_UNDER_ASAN
    GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: no limit can be set under it";
#endif
    GTEST_FLAG_SET(death_test_style, "threadsafe");
  }
};

TEST_F(AllocationFailures, GmpThrowsBadAlloc) {
  // 3^(10^10) needs 2 GB.
  EXPECT_EXIT(exhaust_then_recover([] {
                mpz_t x;
                mpz_init(x);
                mpz_ui_pow_ui(x, 3, 10000000000UL);
              }),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(AllocationFailures, MpfrThrowsBadAlloc) {
  // π to 2^34 bits: 2 GB for the result alone.
  EXPECT_EXIT(exhaust_then_recover([] {
                mpfr_t x;
                mpfr_init2(x, mpfr_prec_t{1} << 34);
                mpfr_const_pi(x, MPFR_RNDN);
              }),
              ::testing::ExitedWithCode(0), "");
}

TEST_F(AllocationFailures, ArbAndFlintThrowBadAlloc) {
  // FLINT's allocator (Arb's mantissas and FLINT's own blocks): a terabyte asked for at once.
  EXPECT_EXIT(exhaust_then_recover([] { flint_free(flint_malloc(std::size_t{1} << 40)); }),
              ::testing::ExitedWithCode(0), "");
  EXPECT_EXIT(exhaust_then_recover([] {
                fmpz_t x;
                fmpz_init(x);
                fmpz_ui_pow_ui(x, 3, 10000000000UL);
              }),
              ::testing::ExitedWithCode(0), "");
}

// Another library's GMP allocators (a Python process with gmpy2's, say): malloc with a count.
int foreign_allocations = 0;
void* foreign_allocate(std::size_t n) { return ++foreign_allocations, std::malloc(n); }
void* foreign_reallocate(void* p, std::size_t, std::size_t n) { return std::realloc(p, n); }
void foreign_free(void* p, std::size_t) { std::free(p); }

TEST_F(AllocationFailures, AnotherLibrarysGmpAllocatorsAreLeftInPlace) {
  EXPECT_EXIT(
      {
        mp_set_memory_functions(foreign_allocate, foreign_reallocate, foreign_free);
        const bool routed = route_gmp_allocation_failures();
        mpz_t x;
        mpz_init_set_ui(x, 7);
        mpz_mul_2exp(x, x, 1000);
        mpz_clear(x);
        std::_Exit(!routed && foreign_allocations > 0 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace regrasp
