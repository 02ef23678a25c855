# regrasp::experiments — the studies and the thesis's reproductions over the library and both
# backends: the paired sampling study (its raw data, merge and reports) and Tables 3.1–3.3 and
# 4.1–4.5, testable without the program.
embed_files(TABLE_ENTRIES TABLE_COUNT ${PROJECT_SOURCE_DIR}/examples/data/thesis thesis_table_ .csv 3_1 3_2 3_3
            4_1 4_2 4_3 4_4 4_5)
embed_files(THRESHOLD_ENTRIES THRESHOLD_COUNT ${PROJECT_SOURCE_DIR}/examples/data/thesis "" .csv conclusion_thresholds)
configure_file(src/thesis_tables.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/thesis_tables.cpp @ONLY)

add_library(regrasp_experiments
  src/backend_by_name.cpp
  src/chapter3_reproduction.cpp
  src/chapter4_reproduction.cpp
  src/collision_study.cpp
  src/conformance_kit.cpp
  src/conformance_score.cpp
  src/reproduction_plots.cpp
  src/conformance_nonconvex.cpp
  src/conclusion_thresholds.cpp
  src/sampling_study.cpp
  src/study_file.cpp
  src/study_report.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/thesis_tables.cpp)
add_library(regrasp::experiments ALIAS regrasp_experiments)
set_target_properties(regrasp_experiments PROPERTIES EXPORT_NAME experiments OUTPUT_NAME regrasp_experiments)
target_include_directories(regrasp_experiments PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(regrasp_experiments PUBLIC regrasp::core regrasp::sampled regrasp::exact
                      PRIVATE $<BUILD_INTERFACE:regrasp_options>)
install(TARGETS regrasp_experiments EXPORT regraspTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/regrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
