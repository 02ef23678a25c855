# The `regrasp` program and a small example of the library API (the built-in data in data/ are
# compiled into the libraries: lib/ and lib/experiments/).

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_executable(regrasp
  regrasp/main.cpp
  regrasp/cli_common.cpp
  regrasp/check_command.cpp
  regrasp/conformance_command.cpp
  regrasp/explain_command.cpp
  regrasp/ordered_answers.cpp
  regrasp/query_lines.cpp
  regrasp/graph_command.cpp
  regrasp/graph_options.cpp
  regrasp/output_files.cpp
  regrasp/draw_command.cpp
  regrasp/plan_command.cpp
  regrasp/reproduce_command.cpp
  regrasp/roadmap_cli.cpp
  regrasp/roadmap_command.cpp
  regrasp/study_command.cpp)
target_include_directories(regrasp PRIVATE regrasp)
target_link_libraries(regrasp PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp::experiments Boost::program_options regrasp_options)
install(TARGETS regrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The library-use example: builds here against the targets, and in tests/ against an install.
add_executable(regrasp_api_example consumer/api_example.cpp)
target_link_libraries(regrasp_api_example PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp::experiments regrasp_options)

# The Python module (docs/python.md).
add_subdirectory(python)

# What sampling misses at notches of the non-convex built-ins (docs/sampling-study.md).
add_executable(regrasp_notch_misses studies/notch_misses.cpp)
target_link_libraries(regrasp_notch_misses PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp_options)
