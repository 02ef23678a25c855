# regrasp::core — the model both backends share (MODEL §1–§7, §9). No CGAL type in its API.
add_library(regrasp_core
  src/body_collision.cpp
  src/checker.cpp
  src/contact.cpp
  src/contact_motion.cpp
  src/convex_polygon.cpp
  src/environment.cpp
  src/finger_mapping.cpp
  src/finger_radius.cpp
  src/finger_travel.cpp
  src/form_closure.cpp
  src/grasp.cpp
  src/grasp_graph.cpp
  src/json_format.cpp
  src/motion_collision.cpp
  src/offset_boundary.cpp
  src/parallel_for.cpp
  src/placement.cpp
  src/random.cpp
  src/random_grasps.cpp
  src/random_polygon.cpp
  src/rational.cpp
  src/regrasp_motion.cpp
  src/roadmap.cpp
  src/roadmap_query.cpp
  src/svg_drawing.cpp)
add_library(regrasp::core ALIAS regrasp_core)
set_target_properties(regrasp_core PROPERTIES EXPORT_NAME core OUTPUT_NAME regrasp_core)
find_library(MPFR_LIBRARY mpfr REQUIRED)
target_include_directories(regrasp_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(regrasp_core
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads $<BUILD_INTERFACE:${GMPXX_LIBRARY}> $<BUILD_INTERFACE:${GMP_LIBRARY}>
         $<INSTALL_INTERFACE:regrasp::gmp>
  PRIVATE $<BUILD_INTERFACE:regrasp_options> ${MPFR_LIBRARY})
install(TARGETS regrasp_core EXPORT regraspTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/regrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
