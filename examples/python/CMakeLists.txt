# The Python module `regrasp` (docs/python.md): the package in regrasp/ with its C++ side
# `regrasp._regrasp` (pybind11), assembled in <build>/python/regrasp/ so that
# PYTHONPATH=<build>/python imports it without pip. Built when Debian's python3-dev and
# python3-pybind11 are found, and not in the sanitizer or fuzz builds (a Python process does not
# load ASan's runtime).
set(REGRASP_PYTHON_DIR "" CACHE INTERNAL "where the Python package is assembled, if built")
if(NOT REGRASP_PYTHON OR REGRASP_SANITIZE OR REGRASP_FUZZ)
  return()
endif()
# Debian's interpreter, for which install-deps.sh installs pybind11, pytest and Hypothesis (not
# another one first on the PATH).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.10 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "regrasp: the Python module is not built (it needs python3-dev and python3-pybind11)")
  return()
endif()
set(package_dir ${CMAKE_BINARY_DIR}/python/regrasp)
# NO_EXTRAS: no link-time optimisation (a long serial link step) and no stripping.
pybind11_add_module(_regrasp NO_EXTRAS regrasp_module.cpp python_values.cpp)
target_link_libraries(_regrasp PRIVATE regrasp::core regrasp::sampled regrasp::exact regrasp::experiments regrasp_options)
set_target_properties(_regrasp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# The package's Python files beside the module, copied at every build.
set(sources __init__.py answers.py strategies.py __init__.pyi strategies.pyi _regrasp.pyi py.typed)
set(copies)
foreach(f ${sources})
  add_custom_command(OUTPUT ${package_dir}/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/regrasp/${f} ${package_dir}/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regrasp/${f})
  list(APPEND copies ${package_dir}/${f})
endforeach()
add_custom_target(regrasp_python_package ALL DEPENDS ${copies})
add_dependencies(_regrasp regrasp_python_package)
set(REGRASP_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "where the Python package is assembled, if built")
set(REGRASP_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "the interpreter the module is built for")
# `cmake --install`: the package into the prefix's site-packages as a virtual environment lays
# it out (lib/python3.X/site-packages), so that `cmake --install <build> --prefix <venv>` makes
# `import regrasp` work in that environment; for another layout set REGRASP_PYTHON_INSTALL_DIR
# (relative to the prefix: lib/python3/dist-packages is Debian's own for /usr).
set(REGRASP_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "where cmake --install puts the Python package, relative to the prefix")
install(TARGETS _regrasp LIBRARY DESTINATION ${REGRASP_PYTHON_INSTALL_DIR}/regrasp COMPONENT python)
list(TRANSFORM sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/regrasp/ OUTPUT_VARIABLE source_paths)
install(FILES ${source_paths} DESTINATION ${REGRASP_PYTHON_INSTALL_DIR}/regrasp COMPONENT python)
