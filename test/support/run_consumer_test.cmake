# ctest driver: install the build tree to a scratch prefix, then configure, build and run
# examples/consumer_cmake against it (proves find_package(pliant CONFIG REQUIRED) works).
set(prefix "${BUILD_DIR}/consumer_test/install")
set(consumer_build "${BUILD_DIR}/consumer_test/build")
file(REMOVE_RECURSE "${BUILD_DIR}/consumer_test")
string(REPLACE "|" ";" consumer_args "${CONSUMER_ARGS}")  # e.g. the sanitizer build's compiler and flags
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${prefix}"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/examples/consumer_cmake;-B;${consumer_build};-DCMAKE_PREFIX_PATH=${prefix};-DCMAKE_BUILD_TYPE=Release;${consumer_args}"
    "${CMAKE_COMMAND};--build;${consumer_build}"
    "${consumer_build}/pliant_consumer")
  execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer test step failed (${rc}): ${step}\n${out}\n${err}")
  endif()
endforeach()
message(STATUS "consumer test passed: ${out}")
