# One fuzz target per input the program reads from users (docs/testing.md, "Fuzzing"): a
# `check` line, an environment file, a polygon file, a sampling-study shard, a collision-study shard, a saved roadmap, another program's conformance answers, a conformance suite's files, the
# Python module's query texts. `<name>_corpus` runs the
# target over corpus/<name>/ (a regular test, CTest label `fuzz`); with REGRASP_FUZZ (clang)
# `<name>_fuzz` is the libFuzzer program.
foreach(target check_line environment_file polygon_file study_file collision_study_file saved_roadmap conformance_answers
               conformance_suite python_call)
  add_executable(${target}_corpus ${target}_fuzz.cpp corpus_driver.cpp)
  target_link_libraries(${target}_corpus PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp::experiments regrasp_options)
  target_include_directories(${target}_corpus PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  add_test(NAME fuzz_corpus_${target} COMMAND ${target}_corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz_corpus_${target} PROPERTIES LABELS fuzz)
  if(REGRASP_FUZZ)
    add_executable(${target}_fuzz ${target}_fuzz.cpp)
    target_link_libraries(${target}_fuzz PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp::experiments regrasp_options)
    target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
