# The `regrasp` program, its built-in data, and a small example of the library API.

# Built-in data are compiled in, so the program works wherever it is copied or installed.
# embed_files(VAR COUNT DIR PREFIX SUFFIX NAMES...): C++ initialisers {"name", R"(text)"} of
# DIR/PREFIX<name>SUFFIX, and their number; editing a file reconfigures.
function(embed_files var count dir prefix suffix)
  set(entries "")
  set(n 0)
  foreach(name ${ARGN})
    set(file ${dir}/${prefix}${name}${suffix})
    file(READ ${file} text)
    string(APPEND entries "    {\"${name}\", R\"regrasp_data(${text})regrasp_data\"},\n")
    math(EXPR n "${n} + 1")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
  endforeach()
  set(${var} "${entries}" PARENT_SCOPE)
  set(${count} ${n} PARENT_SCOPE)
endfunction()
embed_files(POLYGON_ENTRIES POLYGON_COUNT ${CMAKE_CURRENT_SOURCE_DIR}/data/polygons "" .json P1 P2 P3 P4)
embed_files(ENVIRONMENT_ENTRIES ENVIRONMENT_COUNT ${CMAKE_CURRENT_SOURCE_DIR}/data/environments "" .json
            open cluttered narrow_passage)
embed_files(TABLE_ENTRIES TABLE_COUNT ${CMAKE_CURRENT_SOURCE_DIR}/data/thesis thesis_table_ .csv 3_1 3_2 3_3
            4_1 4_2 4_3 4_4 4_5)
configure_file(regrasp/builtin_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp @ONLY)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_executable(regrasp
  regrasp/main.cpp
  regrasp/cli_common.cpp
  regrasp/check_command.cpp
  regrasp/graph_command.cpp
  regrasp/graph_report.cpp
  regrasp/draw_command.cpp
  regrasp/plan_command.cpp
  regrasp/reproduce_command.cpp
  regrasp/roadmap_cli.cpp
  regrasp/roadmap_command.cpp
  regrasp/roadmap_reproduction.cpp
  regrasp/sampling_study.cpp
  regrasp/study_command.cpp
  regrasp/study_report.cpp
  regrasp/svg_plot.cpp
  regrasp/text_table.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp)
target_include_directories(regrasp PRIVATE regrasp)
target_link_libraries(regrasp PRIVATE regrasp::core regrasp::sampled regrasp::exact Boost::program_options regrasp_options)
install(TARGETS regrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The library-use example: builds here against the targets, and in tests/ against an install.
add_executable(regrasp_api_example consumer/api_example.cpp)
target_link_libraries(regrasp_api_example PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp_options)
