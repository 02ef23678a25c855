# The `regrasp` program, its built-in data, and a small example of the library API.

# Built-in data are compiled in, so the program works wherever it is copied or installed.
set(polygon_entries "")
set(POLYGON_COUNT 0)
foreach(name P1 P2 P3 P4)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/data/polygons/${name}.json)
  file(READ ${file} text)
  string(APPEND polygon_entries "    {\"${name}\", R\"regrasp_data(${text})regrasp_data\"},\n")
  math(EXPR POLYGON_COUNT "${POLYGON_COUNT} + 1")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
set(table_entries "")
set(TABLE_COUNT 0)
foreach(name 3_1 3_2 3_3)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/data/thesis/thesis_table_${name}.csv)
  file(READ ${file} text)
  string(APPEND table_entries "    {\"${name}\", R\"regrasp_data(${text})regrasp_data\"},\n")
  math(EXPR TABLE_COUNT "${TABLE_COUNT} + 1")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
endforeach()
set(POLYGON_ENTRIES "${polygon_entries}")
set(TABLE_ENTRIES "${table_entries}")
configure_file(regrasp/builtin_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp @ONLY)

find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

add_executable(regrasp
  regrasp/main.cpp
  regrasp/cli_common.cpp
  regrasp/check_command.cpp
  regrasp/graph_command.cpp
  regrasp/graph_report.cpp
  regrasp/draw_command.cpp
  regrasp/reproduce_command.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp)
target_include_directories(regrasp PRIVATE regrasp)
target_link_libraries(regrasp PRIVATE regrasp::core regrasp::sampled Boost::program_options regrasp_options)
install(TARGETS regrasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The library-use example: builds here against the targets, and in tests/ against an install.
add_executable(regrasp_api_example consumer/api_example.cpp)
target_link_libraries(regrasp_api_example PRIVATE regrasp::core regrasp::sampled regrasp_options)
