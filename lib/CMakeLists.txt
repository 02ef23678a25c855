# regrasp::core — the model both backends share (docs/model.md §1–§7, §9). No CGAL type in its API.
embed_files(POLYGON_ENTRIES POLYGON_COUNT ${PROJECT_SOURCE_DIR}/examples/data/polygons "" .json P1 P2 P3 P4 L L20 U star comb)
embed_files(ENVIRONMENT_ENTRIES ENVIRONMENT_COUNT ${PROJECT_SOURCE_DIR}/examples/data/environments "" .json
            open cluttered narrow_passage slot)
configure_file(src/io/builtin_data.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp @ONLY)
# The version and commit the outputs record, refreshed at every build (cmake/ProgramVersion.cmake).
add_custom_target(regrasp_program_version ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/program_version.cpp -P ${PROJECT_SOURCE_DIR}/cmake/ProgramVersion.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/program_version.cpp
  COMMENT "regrasp: recording the version and commit")

add_library(regrasp_core
  src/decide/answers.cpp
  src/decide/body_collision.cpp
  src/decide/body_motion.cpp
  src/decide/checker.cpp
  src/decide/motion_validator.cpp
  src/decide/sequential_orders.cpp
  src/decide/state_report.cpp
  src/io/answer_json.cpp
  src/io/graph_report.cpp
  src/io/json_format.cpp
  src/io/json_input.cpp
  src/io/json_lines.cpp
  src/io/json_sink.cpp
  src/io/oracle.cpp
  src/io/plain_json.cpp
  src/io/plan_report.cpp
  src/io/problem_cache.cpp
  src/io/report_html.cpp
  src/io/roadmap_report.cpp
  src/io/svg_drawing.cpp
  src/io/svg_plot.cpp
  src/io/text_table.cpp
  src/model/finger_position.cpp
  src/model/interruption.cpp
  src/model/memory_reserve.cpp
  src/model/number_allocation.cpp
  src/model/contact_route.cpp
  src/model/polygon.cpp
  src/model/environment.cpp
  src/model/obstacle_index.cpp
  src/model/finger_locus.cpp
  src/model/finger_mapping.cpp
  src/model/finger_radius.cpp
  src/model/finger_state.cpp
  src/model/finger_travel.cpp
  src/model/grasp.cpp
  src/model/offset_boundary.cpp
  src/model/placement.cpp
  src/model/placement_turn.cpp
  src/model/random.cpp
  src/model/random_polygon.cpp
  src/model/rational.cpp
  src/model/simple_polygon.cpp
  src/model/regrasp_motion.cpp
  src/plan/grasp_graph.cpp
  src/plan/motion_collision.cpp
  src/plan/parallel_for.cpp
  src/plan/random_grasps.cpp
  src/plan/roadmap.cpp
  src/plan/roadmap_query.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_data.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/program_version.cpp)
add_library(regrasp::core ALIAS regrasp_core)
add_dependencies(regrasp_core regrasp_program_version)
set_target_properties(regrasp_core PROPERTIES EXPORT_NAME core OUTPUT_NAME regrasp_core)
target_include_directories(regrasp_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                               $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(regrasp_core
  PUBLIC nlohmann_json::nlohmann_json Threads::Threads GMP::gmpxx
  PRIVATE $<BUILD_INTERFACE:regrasp_options> MPFR::mpfr)
install(TARGETS regrasp_core EXPORT regraspTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/regrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

