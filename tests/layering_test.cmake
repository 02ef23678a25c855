# The layers of the library hold (docs/library.md): a file of lib/ in layer model, decide, plan or
# io includes regrasp headers of its own layer or of layers above it only; the core includes
# nothing of the backends or the experiments; the public headers of regrasp::exact name no Arb
# type; the backends include nothing of plan, io or the experiments; the experiments and the
# program include public headers only; no file of tests/ includes a header by a path into a src/
# folder; and the independent re-checker (tests/recheck/) includes no regrasp header.
#   cmake -DSOURCE_DIR=<repository> -P layering_test.cmake
set(layers model decide plan io)
set(failures "")
file(GLOB_RECURSE core_files ${SOURCE_DIR}/lib/include/regrasp/*.hpp ${SOURCE_DIR}/lib/src/*.cpp)
foreach(file ${core_files})
  file(RELATIVE_PATH rel ${SOURCE_DIR}/lib ${file})
  string(REGEX MATCH "(include/regrasp|src)/([a-z]+)/" _ ${rel})
  set(own ${CMAKE_MATCH_2})
  list(FIND layers "${own}" own_rank)
  if(own_rank LESS 0)
    continue()
  endif()
  file(STRINGS ${file} includes REGEX "^#include \"regrasp/")
  foreach(line ${includes})
    string(REGEX MATCH "regrasp/([a-z_]+)/" _ "${line}")
    set(used ${CMAKE_MATCH_1})
    list(FIND layers "${used}" used_rank)
    if(used_rank LESS 0 OR used_rank GREATER own_rank)
      string(APPEND failures "\n  ${rel} (layer ${own}) includes ${line}")
    endif()
  endforeach()
endforeach()
# Every line of `files` matching `regex` is a failure, described by `what`.
function(forbid files regex what)
  foreach(file ${files})
    file(STRINGS ${file} found REGEX "${regex}")
    if(found)
      string(APPEND failures "\n  ${file} ${what}: ${found}")
    endif()
  endforeach()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()
file(GLOB exact_public ${SOURCE_DIR}/exact/include/regrasp/exact/*.hpp)
forbid("${exact_public}" "arb_|arf_|acb_|mag_t|flint|#include <arb|#include \"ball" "names Arb in a public header")
file(GLOB_RECURSE test_files ${SOURCE_DIR}/tests/*.cpp ${SOURCE_DIR}/tests/*.hpp)
forbid("${test_files}" "^#include \"[^\"]*src/" "includes through a src/ path")
# The independent re-checker includes nothing of the code it re-checks.
file(GLOB recheck_files ${SOURCE_DIR}/tests/recheck/*.cpp ${SOURCE_DIR}/tests/recheck/*.hpp)
forbid("${recheck_files}" "^#include \"(regrasp/|[^\"]*(model_fixtures|motion_query|generators|backends))"
       "includes the code it re-checks")
# The backends use the model and the decisions' vocabulary, not the planners, io or experiments.
file(GLOB_RECURSE backend_files ${SOURCE_DIR}/sampled/*.cpp ${SOURCE_DIR}/sampled/*.hpp ${SOURCE_DIR}/exact/*.cpp
     ${SOURCE_DIR}/exact/*.hpp)
forbid("${backend_files}" "^#include \"regrasp/(plan|io|experiments)/" "includes a layer above the backends")
# The experiments and the program (with the Python module) use the public headers only: every
# quoted include is a regrasp/ header or a file beside the including one.
file(GLOB_RECURSE client_files ${SOURCE_DIR}/lib/experiments/*.cpp ${SOURCE_DIR}/lib/experiments/*.hpp
     ${SOURCE_DIR}/examples/regrasp/*.cpp ${SOURCE_DIR}/examples/regrasp/*.hpp ${SOURCE_DIR}/examples/python/*.cpp)
foreach(file ${client_files})
  get_filename_component(dir ${file} DIRECTORY)
  file(STRINGS ${file} includes REGEX "^#include \"")
  foreach(line ${includes})
    string(REGEX MATCH "^#include \"([^\"]+)\"" _ "${line}")
    set(header ${CMAKE_MATCH_1})
    if(NOT header MATCHES "^regrasp/" AND NOT EXISTS ${dir}/${header})
      file(RELATIVE_PATH rel ${SOURCE_DIR} ${file})
      string(APPEND failures "\n  ${rel} includes a private header: ${line}")
    endif()
  endforeach()
endforeach()
if(failures)
  message(FATAL_ERROR "layering broken:${failures}")
endif()
list(LENGTH core_files n)
message(STATUS "layering holds in ${n} files of lib/")
