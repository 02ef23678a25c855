// The one entry point every fuzz target defines (libFuzzer's): it must return 0 for any input
// and never crash, leak or hang. Built with clang's libFuzzer it is fuzzed (scripts/fuzz.sh);
// built with any compiler it runs over the committed corpus as a regular test
// (corpus_driver.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
