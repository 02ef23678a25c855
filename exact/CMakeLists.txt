# regrasp::exact — certified decisions (docs/model.md §8): Arb ball arithmetic at rising precision.
find_package(CGAL 5.5 REQUIRED)
add_library(regrasp_exact src/allocation_failures.cpp src/ball.cpp src/certified_boundary.cpp src/certified_collision.cpp
  src/algebraic_separation.cpp src/certified_motion.cpp src/motion_advancement.cpp src/swept_rotation.cpp src/contact_placement.cpp src/contact_regrasp.cpp src/exact_checker.cpp src/grasp_decision.cpp src/interval_filter.cpp src/static_grasp_filter.cpp src/motion_ends.cpp src/order_sweeps.cpp src/parallel_touch.cpp src/stage_conditions.cpp src/stage_search.cpp
  src/certified_locus.cpp src/certified_span.cpp src/locus_junction.cpp src/locus_route_check.cpp src/notch_crossing.cpp src/notch_route_stage.cpp src/notch_state.cpp src/rational_polynomial.cpp src/state_enclosure.cpp
  src/epsilon_bounds.cpp src/grasp_quality.cpp src/state_contacts.cpp)
add_library(regrasp::exact ALIAS regrasp_exact)
set_target_properties(regrasp_exact PROPERTIES EXPORT_NAME exact OUTPUT_NAME regrasp_exact)
target_include_directories(regrasp_exact PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# CGAL::CGAL brings -frounding-math, which interval arithmetic needs with GCC.
# Arb is private: no public header of regrasp::exact names an Arb type (ball arithmetic stays in
# src/); a static library still passes it on to the link.
target_link_libraries(regrasp_exact PUBLIC regrasp_core
                      PRIVATE Arb::arb $<BUILD_INTERFACE:regrasp_options> $<BUILD_INTERFACE:CGAL::CGAL>)
install(TARGETS regrasp_exact EXPORT regraspTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/regrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The private headers (ball arithmetic, the certified boundary, the interval filter) for the
# unit tests that check them directly; not installed.
add_library(regrasp_exact_internals INTERFACE)
target_include_directories(regrasp_exact_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(regrasp_exact_internals INTERFACE regrasp_exact Arb::arb CGAL::CGAL)
