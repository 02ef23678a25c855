# Built-in data are compiled in, so the library and the program work wherever they are copied or
# installed.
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
