# Tests: unit (GoogleTest) and end-to-end tests of the program, all through CTest.
find_package(GTest REQUIRED)
find_package(CGAL 5.5 REQUIRED)
include(GoogleTest)

find_library(MPFI_LIBRARY mpfi REQUIRED)
find_package(rapidcheck REQUIRED)

# The independent re-checker: its own model of the specification, linked against GMP, MPFR,
# MPFI and nlohmann-json only (tests/recheck/recheck.hpp). The boundary is enforced here and by
# the test recheck_is_independent.
add_library(regrasp_recheck STATIC
  recheck/answer_checks.cpp
  recheck/conditions.cpp
  recheck/finger_locus.cpp
  recheck/locus_route.cpp
  recheck/simple_grasps.cpp
  recheck/motion_checks.cpp
  recheck/motions.cpp
  recheck/reading.cpp)
target_include_directories(regrasp_recheck PUBLIC recheck)
target_link_libraries(regrasp_recheck PUBLIC GMP::gmpxx ${MPFI_LIBRARY} MPFR::mpfr nlohmann_json::nlohmann_json
                      PRIVATE regrasp_options)
get_target_property(recheck_links regrasp_recheck LINK_LIBRARIES)
foreach(lib ${recheck_links})
  if(lib MATCHES "^regrasp(::|_)(core|sampled|exact|experiments|exact_internals|test_support)")
    message(FATAL_ERROR "regrasp_recheck must not link ${lib}: it re-checks that code")
  endif()
endforeach()
add_library(regrasp_test_support STATIC support/boundary_cases.cpp support/generators.cpp support/motion_query.cpp)
target_include_directories(regrasp_test_support PUBLIC support)
target_link_libraries(regrasp_test_support PUBLIC regrasp::core regrasp::sampled regrasp::exact GTest::gtest_main
                      rapidcheck ${MPFI_LIBRARY} MPFR::mpfr regrasp_recheck PRIVATE regrasp_options)

add_executable(regrasp_unit_tests
  unit/exact/allocation_failures_test.cpp
  unit/exact/contact_placement_test.cpp
  unit/exact/notch_route_stage_test.cpp
  unit/exact/degenerate_with_cause_test.cpp
  unit/exact/exact_checker_test.cpp
  unit/exact/grasp_quality_test.cpp
  unit/exact/interval_filter_test.cpp
  unit/exact/certified_locus_test.cpp
  unit/exact/certified_span_test.cpp
  unit/exact/notch_crossing_test.cpp
  unit/exact/notch_state_test.cpp
  unit/exact/locus_junction_test.cpp
  unit/exact/piece_rules_test.cpp
  unit/exact/rational_polynomial_test.cpp
  unit/exact/span_index_test.cpp
  unit/exact/static_grasp_filter_test.cpp
  unit/experiments/backend_by_name_test.cpp
  unit/experiments/conclusion_thresholds_test.cpp
  unit/experiments/conformance_kit_test.cpp
  unit/experiments/reproduction_plots_test.cpp
  unit/io/builtin_polygons_test.cpp
  unit/io/json_format_test.cpp
  unit/io/json_sink_test.cpp
  unit/io/plain_json_test.cpp
  unit/io/problem_cache_test.cpp
  unit/io/report_html_test.cpp
  unit/io/roadmap_report_test.cpp
  unit/io/svg_drawing_test.cpp
  unit/model/condition_test.cpp
  unit/model/contact_route_test.cpp
  unit/model/polygon_test.cpp
  unit/model/environment_test.cpp
  unit/model/finger_locus_test.cpp
  unit/model/finger_mapping_test.cpp
  unit/model/finger_position_test.cpp
  unit/model/finger_travel_test.cpp
  unit/model/form_closure_test.cpp
  unit/model/interruption_test.cpp
  unit/model/offset_boundary_test.cpp
  unit/model/positive_span_test.cpp
  unit/model/random_polygon_test.cpp
  unit/model/rational_test.cpp
  unit/model/regrasp_motion_test.cpp
  unit/model/simple_polygon_test.cpp
  unit/plan/grasp_graph_test.cpp
  unit/plan/motion_collision_test.cpp
  unit/plan/narrow_passage_test.cpp
  unit/plan/nonconvex_body_test.cpp
  unit/plan/random_test.cpp
  unit/plan/slot_test.cpp
  unit/plan/roadmap_test.cpp
  unit/recheck/recheck_test.cpp
  unit/recheck/recheck_finger_locus_test.cpp
  unit/sampled/locus_sampling_test.cpp
  unit/sampled/sampled_checker_test.cpp)
target_link_libraries(regrasp_unit_tests PRIVATE regrasp_test_support regrasp_exact_internals regrasp::experiments regrasp_options)
target_compile_definitions(regrasp_unit_tests PRIVATE REGRASP_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
                                                      REGRASP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(regrasp_unit_tests PROPERTIES LABELS unit)
# CGAL 5.5's arrangement iterators (in the offset the finger locus is checked against) downcast
# list nodes in a way UBSan's vptr check flags, inside CGAL's headers: off for that one file.
if(REGRASP_SANITIZE OR REGRASP_FUZZ)
  set_source_files_properties(unit/model/finger_locus_test.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=vptr)
endif()

# Property-based cross-checks of the two backends. CI's budget and seed are fixed
# here; RC_PARAMS in the environment of a direct run of the binary overrides them, e.g.
#   RC_PARAMS="max_success=100000 seed=7" build/release/tests/regrasp_property_tests
add_executable(regrasp_property_tests
  property/invariance_test.cpp
  property/model_properties_test.cpp
  property/obstacle_properties_test.cpp
  property/recheck_properties_test.cpp
  property/sampling_bounds_test.cpp
  property/static_agreement_test.cpp)
target_link_libraries(regrasp_property_tests PRIVATE regrasp_test_support regrasp_options)
set(REGRASP_PROPERTY_PARAMS "seed=20261214 max_success=500" CACHE STRING "RC_PARAMS for the property tests under CTest")
gtest_discover_tests(regrasp_property_tests PROPERTIES LABELS property ENVIRONMENT "RC_PARAMS=${REGRASP_PROPERTY_PARAMS}"
                     DISCOVERY_TIMEOUT 60)

add_executable(regrasp_cli_tests cli/check_command_test.cpp cli/conformance_command_test.cpp cli/explain_command_test.cpp cli/graph_command_test.cpp cli/hostile_input_test.cpp
                                 cli/study_command_test.cpp)
target_link_libraries(regrasp_cli_tests PRIVATE regrasp_test_support regrasp_options)
target_compile_definitions(regrasp_cli_tests PRIVATE REGRASP_PROGRAM="$<TARGET_FILE:regrasp>"
                                                     REGRASP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                     REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(regrasp_cli_tests regrasp)
gtest_discover_tests(regrasp_cli_tests PROPERTIES LABELS cli)

# The program's outputs against the golden files, and the commands of the README and docs/ as
# shown. Release builds only: the sanitizer build runs the same commands in the cli tests, and
# these compare bytes, which a slower instrumented program prints alike.
add_executable(regrasp_output_tests cli/golden_output_test.cpp cli/docs_examples_test.cpp cli/conformance_suite_test.cpp)
target_link_libraries(regrasp_output_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json regrasp_options)
target_compile_definitions(regrasp_output_tests PRIVATE REGRASP_PROGRAM="$<TARGET_FILE:regrasp>"
                                                        REGRASP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                                        REGRASP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                                                        REGRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(regrasp_output_tests regrasp)
gtest_discover_tests(regrasp_output_tests PROPERTIES LABELS output)
# The committed gallery and reports rendered by a real browser (Debian's chromium --headless,
# tests/browser/rendered_pictures.py): skipped, saying so, where chromium is absent. Its own
# label: it reads committed files only, so the sanitizer runs and the mutants leave it out. Started
# first (COST): it is long and mostly waits for the browser.
find_package(Python3 COMPONENTS Interpreter QUIET)
if(Python3_Interpreter_FOUND)
  add_test(NAME browser_renders_the_gallery_and_reports
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/rendered_pictures.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(browser_renders_the_gallery_and_reports PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 600 COST 1000
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()

# The library's layers hold (docs/library.md).
add_test(NAME library_layers_hold COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.cmake)
# Every source file's tests findable by name (tests/source_tests.md).
add_test(NAME source_tests_are_findable COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/source_tests_test.cmake)
set_tests_properties(library_layers_hold source_tests_are_findable PROPERTIES LABELS unit)

# The library as another project uses it: install to a scratch prefix, build examples/consumer.
add_test(NAME consumer_builds_against_installed_package
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(consumer_builds_against_installed_package PROPERTIES LABELS "install" TIMEOUT 600)

# Benchmarks are programs, not tests (no timing assertions anywhere).
if(REGRASP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(regrasp_benchmarks benchmark/regrasp_benchmarks.cpp)
  target_link_libraries(regrasp_benchmarks PRIVATE regrasp::core regrasp::sampled regrasp::exact benchmark::benchmark regrasp_options)
  # The exact backend's private headers, for the parts benchmarked before the oracle takes them.
  target_include_directories(regrasp_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/exact/src)
  target_compile_definitions(regrasp_benchmarks PRIVATE REGRASP_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/data"
                                                       REGRASP_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  set_target_properties(regrasp_benchmarks PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/benchmark)
endif()

# Fuzz targets: each runs over its committed corpus as a test with any compiler, and is fuzzed
# with clang's libFuzzer in the `fuzz` preset (scripts/fuzz.sh).
add_subdirectory(fuzz)

# The Python module's tests (tests/python/: pytest and Hypothesis, Debian's python3-pytest and
# python3-hypothesis), against the package assembled in the build tree and the program, and the
# package installed from this build by pip and by cmake --install (test_packaging.py). Nothing
# is written beside the tests: no bytecode, no pytest cache, no Hypothesis database.
if(REGRASP_PYTHON_DIR)
  execute_process(COMMAND ${REGRASP_PYTHON_EXECUTABLE} -c "import pytest, hypothesis, jsonschema" RESULT_VARIABLE python_test_modules
                  OUTPUT_QUIET ERROR_QUIET)
  if(python_test_modules EQUAL 0)
    add_test(NAME python_module COMMAND ${REGRASP_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                        ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_module PROPERTIES LABELS python WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                         ENVIRONMENT "PYTHONPATH=${REGRASP_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;REGRASP_PROGRAM=$<TARGET_FILE:regrasp>;REGRASP_TEST_BUILD_DIR=${CMAKE_BINARY_DIR}")
  else()
    message(STATUS "regrasp: the Python module's tests need python3-pytest, python3-hypothesis and python3-jsonschema")
  endif()
endif()
