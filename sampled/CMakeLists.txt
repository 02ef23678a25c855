# regrasp::sampled — the thesis's sampled decisions (docs/model.md §7), plain double precision.
add_library(regrasp_sampled src/locus_sampling.cpp src/sampled_checker.cpp)
add_library(regrasp::sampled ALIAS regrasp_sampled)
set_target_properties(regrasp_sampled PROPERTIES EXPORT_NAME sampled OUTPUT_NAME regrasp_sampled)
target_include_directories(regrasp_sampled PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(regrasp_sampled PUBLIC regrasp_core PRIVATE $<BUILD_INTERFACE:regrasp_options>)
install(TARGETS regrasp_sampled EXPORT regraspTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/regrasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
