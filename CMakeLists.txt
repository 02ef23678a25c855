cmake_minimum_required(VERSION 3.25)
project(regrasp VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Exact and sampled regrasp planning for convex polygons held by four disc fingers")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries link into the Python module too (examples/python/), a shared object.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(REGRASP_BUILD_TESTS "Build the test suite" ON)
option(REGRASP_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(REGRASP_WERROR "Treat warnings as errors" OFF)
option(REGRASP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REGRASP_FUZZ "Build the fuzz targets with clang's libFuzzer, everything with ASan and UBSan" OFF)
option(REGRASP_PYTHON "Build the Python module when Python and pybind11 are found (not with sanitizers)" ON)

include(GNUInstallDirs)
include(cmake/EmbedFiles.cmake)

# One place for the warning and sanitizer flags every target of ours uses.
add_library(regrasp_options INTERFACE)
target_compile_options(regrasp_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<BOOL:${REGRASP_WERROR}>:-Werror>)
if(REGRASP_SANITIZE)
  target_compile_options(regrasp_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(regrasp_options INTERFACE -fsanitize=address,undefined)
endif()
if(REGRASP_FUZZ)
  # Coverage for libFuzzer in every target of ours; the fuzz programs link its main (tests/fuzz/).
  target_compile_options(regrasp_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                         -fno-sanitize-recover=undefined)
  target_link_options(regrasp_options INTERFACE -fsanitize=address,undefined)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# Find modules for the C libraries (no absolute paths reach the exported targets); they are
# installed with the package so that a consumer's find_package(regrasp) finds them too.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake/modules)
find_package(GMP REQUIRED)
find_package(MPFR REQUIRED)
find_package(Arb REQUIRED)

add_subdirectory(lib)
add_subdirectory(sampled)
add_subdirectory(exact)
# The studies and reproductions, over the library and both backends: defined after them.
add_subdirectory(lib/experiments)
add_subdirectory(examples)
if(REGRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The exported package: find_package(regrasp) gives regrasp::core, regrasp::sampled,
# regrasp::exact and regrasp::experiments (docs/library.md shows a consumer's build).
include(CMakePackageConfigHelpers)
install(EXPORT regraspTargets NAMESPACE regrasp:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/regrasp)
configure_package_config_file(cmake/regraspConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/regraspConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/regrasp)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/regraspConfigVersion.cmake
                                 COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/regraspConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/regraspConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/regrasp)
install(FILES cmake/modules/FindGMP.cmake cmake/modules/FindMPFR.cmake cmake/modules/FindArb.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/regrasp/modules)
