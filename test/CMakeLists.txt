find_package(GTest REQUIRED)
include(GoogleTest)

configure_file(support/test_data.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/pliant_test/test_data.h @ONLY)

# pliant_add_test(NAME source.cc [OMPL_LEAKS] [LIBS lib...]): one gtest executable per test file.
# OMPL_LEAKS: it runs an OMPL planner whose leaks test/sanitizers/lsan.supp suppresses; those
# entries match frames inside OMPL (no frame pointers), so under the sanitizers its allocation
# stacks are unwound with DWARF (scripts/sanitize.sh unwinds the others fast).
function(pliant_add_test name source)
  cmake_parse_arguments(ARG "OMPL_LEAKS" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test ${PROJECT_BINARY_DIR}/test/generated)
  target_link_libraries(${name} PRIVATE pliant::pliant GTest::gtest GTest::gtest_main ${ARG_LIBS})
  pliant_set_warnings(${name})
  set(properties LABELS ${name})
  if(ARG_OMPL_LEAKS AND PLIANT_SANITIZE)
    list(APPEND properties ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

add_subdirectory(core)
add_subdirectory(grid)
add_subdirectory(deform)
add_subdirectory(planning)
add_subdirectory(model)
add_subdirectory(sim)
add_subdirectory(learning)
pliant_add_test(support_rank_correlation_test support/rank_correlation_test.cc)
if(PLIANT_WITH_OMPL)
  add_subdirectory(collision)
  add_subdirectory(io)
  add_subdirectory(ompl_bridge)
  add_subdirectory(app)
  add_subdirectory(cli)
  add_subdirectory(conformance)
endif()

# Umbrella headers: each compiles alone (one generated file per umbrella, compiled with the tests
# against its layer's target), and each includes every public header of its folder (a ctest).
set(pliant_umbrella_layers core grid deform model planning sim learning)
set(pliant_umbrella_target_core pliant::pliant)
set(pliant_umbrella_target_grid pliant::pliant)
set(pliant_umbrella_target_deform pliant::pliant)
set(pliant_umbrella_target_model pliant::pliant)
set(pliant_umbrella_target_planning pliant::pliant)
set(pliant_umbrella_target_sim pliant::pliant)
set(pliant_umbrella_target_learning pliant::pliant)
if(PLIANT_WITH_OMPL)
  list(APPEND pliant_umbrella_layers collision io ompl_bridge app)
  set(pliant_umbrella_target_collision pliant::collision)
  set(pliant_umbrella_target_io pliant::io)
  set(pliant_umbrella_target_ompl_bridge pliant::ompl)
  set(pliant_umbrella_target_app pliant::app)
endif()
foreach(PLIANT_UMBRELLA IN LISTS pliant_umbrella_layers)
  set(umbrella_source ${CMAKE_CURRENT_BINARY_DIR}/generated/umbrella/${PLIANT_UMBRELLA}_umbrella_test.cc)
  configure_file(support/umbrella_header_test.cc.in ${umbrella_source} @ONLY)
  add_library(umbrella_${PLIANT_UMBRELLA}_test OBJECT ${umbrella_source})
  target_link_libraries(umbrella_${PLIANT_UMBRELLA}_test PRIVATE ${pliant_umbrella_target_${PLIANT_UMBRELLA}})
  pliant_set_warnings(umbrella_${PLIANT_UMBRELLA}_test)
endforeach()
add_test(NAME umbrella_headers_complete
  COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include "-DLAYERS=${pliant_umbrella_layers}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/support/check_umbrella_headers.cmake)
set_tests_properties(umbrella_headers_complete PROPERTIES LABELS umbrella)

if(PLIANT_WITH_OMPL)
  set(consumer_args "")
  if(PLIANT_SANITIZE)  # the installed libraries are instrumented: the consumer links the runtimes
    string(REPLACE ";" " " san_flags "${PLIANT_SANITIZER_FLAGS}")
    set(consumer_args "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}|-DCMAKE_CXX_FLAGS=${san_flags}")
  endif()
  add_test(NAME consumer_cmake
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            "-DCONSUMER_ARGS=${consumer_args}"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/support/run_consumer_test.cmake)
  set_tests_properties(consumer_cmake PROPERTIES LABELS consumer TIMEOUT 600 RUN_SERIAL TRUE)
endif()
