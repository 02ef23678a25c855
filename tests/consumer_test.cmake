# Installs the build tree into a scratch prefix, then configures, builds and runs
# examples/consumer against it with find_package(regrasp): the library as a user gets it.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/consumer -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed: ${rc}")
endif()
execute_process(COMMAND ${WORK_DIR}/build/api_example RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "sampled grasp: valid" OR NOT out MATCHES "exact parallel regrasp: valid"
   OR NOT out MATCHES "P1 grasp graph: [0-9]+ parallel edges of 45" OR NOT out MATCHES "oracle: {\"backend\":\"exact\"" OR NOT out MATCHES "thesis Table 3.1: 10 rows")
  message(FATAL_ERROR "the consumer ran with status ${rc} and printed:\n${out}")
endif()
message(STATUS "consumer output:\n${out}")
