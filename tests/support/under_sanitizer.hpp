// REGRASP_UNDER_ASAN defined where the tests are built with AddressSanitizer (GCC's macro or
// clang's feature test): it reserves terabytes of address space, so that no address-space limit
// (setrlimit, ulimit -v) can be set under it, and the tests that need one skip.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define REGRASP_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define REGRASP_UNDER_ASAN 1
#endif
#endif
