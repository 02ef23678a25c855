# regrasp::exact — certified decisions (MODEL §8): Arb ball arithmetic at rising precision.
find_path(ARB_INCLUDE_DIR arb.h REQUIRED)
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)
find_library(FLINT_LIBRARY flint REQUIRED)
find_package(CGAL 5.5 REQUIRED)
add_library(regrasp_exact src/ball.cpp src/certified_boundary.cpp src/certified_collision.cpp src/contact_regrasp.cpp src/exact_checker.cpp src/interval_filter.cpp)
add_library(regrasp::exact ALIAS regrasp_exact)
set_target_properties(regrasp_exact PROPERTIES EXPORT_NAME exact OUTPUT_NAME regrasp_exact)
target_include_directories(regrasp_exact PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}> ${ARB_INCLUDE_DIR})
# CGAL::CGAL brings -frounding-math, which interval arithmetic needs with GCC.
target_link_libraries(regrasp_exact PUBLIC regrasp_core ${ARB_LIBRARY} ${FLINT_LIBRARY}
                      PRIVATE $<BUILD_INTERFACE:regrasp_options> $<BUILD_INTERFACE:CGAL::CGAL>)
install(TARGETS regrasp_exact EXPORT regraspTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/regrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
