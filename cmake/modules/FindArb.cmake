# Finds Arb (Debian: libflint-arb-dev, library flint-arb) and FLINT under it: imported target
# Arb::arb (which links FLINT and MPFR). Installed with regrasp's package.
find_path(ARB_INCLUDE_DIR arb.h)
find_library(ARB_LIBRARY NAMES flint-arb arb)
find_library(FLINT_LIBRARY flint)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Arb REQUIRED_VARS ARB_LIBRARY FLINT_LIBRARY ARB_INCLUDE_DIR)
if(Arb_FOUND AND NOT TARGET Arb::arb)
  if(NOT TARGET MPFR::mpfr)
    find_package(MPFR REQUIRED)
  endif()
  add_library(Arb::flint UNKNOWN IMPORTED)
  set_target_properties(Arb::flint PROPERTIES IMPORTED_LOCATION "${FLINT_LIBRARY}")
  add_library(Arb::arb UNKNOWN IMPORTED)
  set_target_properties(Arb::arb PROPERTIES IMPORTED_LOCATION "${ARB_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${ARB_INCLUDE_DIR}"
                        INTERFACE_LINK_LIBRARIES "Arb::flint;MPFR::mpfr")
endif()
mark_as_advanced(ARB_INCLUDE_DIR ARB_LIBRARY FLINT_LIBRARY)
