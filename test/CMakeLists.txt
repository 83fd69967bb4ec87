find_package(GTest REQUIRED)
include(GoogleTest)

configure_file(support/test_data.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/pliant_test/test_data.h @ONLY)

# pliant_add_test(NAME source.cc [OMPL_LEAKS] [OWN_EXECUTABLE] [LIBS lib...] [DEPENDS target...]):
# one gtest executable per test file, each case a ctest test (Suite.Name) in its own process.
# OMPL_LEAKS: it runs an OMPL planner whose leaks test/sanitizers/lsan.supp suppresses; those
# entries match frames inside OMPL (no frame pointers), so under the sanitizers its allocation
# stacks are unwound with DWARF (scripts/sanitize.sh unwinds the others fast).
# OWN_EXECUTABLE: never shares an executable (the file sets process-wide state, such as OMPL's
# seed, in a static initialiser). DEPENDS: targets built first (e.g. the pliant tool it runs).
#
# PLIANT_UNITY_TESTS (scripts/sanitize.sh): the files of one folder that share OMPL_LEAKS and LIBS
# become one executable, <folder>_tests[_ompl_leaks][_<libs>], unity-built in batches of
# PLIANT_UNITY_TESTS_BATCH_SIZE files; a group of one keeps its own name. Test names stay the same
# and each case still runs in its own process; the LABELS are the folder (ctest -L io), not the
# executable as without the option.
# The groups are made when the folder's CMakeLists.txt ends (cmake_language(DEFER), CMake 3.19).
if(PLIANT_UNITY_TESTS AND CMAKE_VERSION VERSION_LESS 3.19)
  message(FATAL_ERROR "PLIANT_UNITY_TESTS needs CMake >= 3.19 (cmake_language(DEFER)); this is ${CMAKE_VERSION}")
endif()
set(PLIANT_UNITY_TESTS_BATCH_SIZE 8 CACHE STRING "Test files per unity translation unit (PLIANT_UNITY_TESTS)")

# One gtest executable from `sources`, its tests discovered with the label LABEL (one value:
# gtest_discover_tests would split a list into properties).
function(pliant_add_test_executable name)
  cmake_parse_arguments(ARG "OMPL_LEAKS" "LABEL" "SOURCES;LIBS;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/test ${PROJECT_BINARY_DIR}/test/generated)
  target_link_libraries(${name} PRIVATE pliant::pliant GTest::gtest GTest::gtest_main ${ARG_LIBS})
  pliant_set_warnings(${name})
  if(ARG_DEPENDS)
    add_dependencies(${name} ${ARG_DEPENDS})
  endif()
  set(properties LABELS ${ARG_LABEL})
  if(ARG_OMPL_LEAKS AND PLIANT_SANITIZE)
    list(APPEND properties ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::fast_unwind_on_malloc=0")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

function(pliant_add_test name source)
  cmake_parse_arguments(ARG "OMPL_LEAKS;OWN_EXECUTABLE" "" "LIBS;DEPENDS" ${ARGN})
  set(leaks "")
  if(ARG_OMPL_LEAKS)
    set(leaks OMPL_LEAKS)
  endif()
  if(NOT PLIANT_UNITY_TESTS OR ARG_OWN_EXECUTABLE)
    set(label ${name})
    if(PLIANT_UNITY_TESTS)
      _pliant_test_folder(label)
    endif()
    pliant_add_test_executable(${name} ${leaks} SOURCES ${source} LIBS ${ARG_LIBS} DEPENDS ${ARG_DEPENDS}
                               LABEL ${label})
    return()
  endif()
  # Collect: the group is this folder's entry with the same OMPL_LEAKS and LIBS.
  set(key "${leaks}|${ARG_LIBS}")
  get_property(groups DIRECTORY PROPERTY PLIANT_UNITY_TEST_GROUPS)
  if(NOT groups)
    cmake_language(DEFER CALL _pliant_add_unity_tests)
  endif()
  set(group "")
  set(index 0)
  foreach(g IN LISTS groups)
    get_property(g_key DIRECTORY PROPERTY PLIANT_UNITY_TEST_${g}_KEY)
    if(g_key STREQUAL key)
      set(group ${g})
    endif()
    math(EXPR index "${index} + 1")
  endforeach()
  if(group STREQUAL "")
    set(group g${index})
    set_property(DIRECTORY APPEND PROPERTY PLIANT_UNITY_TEST_GROUPS ${group})
    set_property(DIRECTORY PROPERTY PLIANT_UNITY_TEST_${group}_KEY "${key}")
    set_property(DIRECTORY PROPERTY PLIANT_UNITY_TEST_${group}_LEAKS "${leaks}")
    set_property(DIRECTORY PROPERTY PLIANT_UNITY_TEST_${group}_LIBS "${ARG_LIBS}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY PLIANT_UNITY_TEST_${group}_NAMES ${name})
  set_property(DIRECTORY APPEND PROPERTY PLIANT_UNITY_TEST_${group}_SOURCES ${source})
  set_property(DIRECTORY APPEND PROPERTY PLIANT_UNITY_TEST_${group}_DEPENDS ${ARG_DEPENDS})
endfunction()

# The test folder's name (core, ompl_bridge, ...; "support" for test/ itself).
function(_pliant_test_folder out)
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR}/test ${CMAKE_CURRENT_SOURCE_DIR})
  if(folder STREQUAL "")
    set(folder support)
  endif()
  string(REPLACE "/" "_" folder "${folder}")
  set(${out} ${folder} PARENT_SCOPE)
endfunction()

# Deferred to the end of each folder's CMakeLists.txt: one executable per collected group.
function(_pliant_add_unity_tests)
  _pliant_test_folder(folder)
  get_property(groups DIRECTORY PROPERTY PLIANT_UNITY_TEST_GROUPS)
  foreach(g IN LISTS groups)
    get_property(names DIRECTORY PROPERTY PLIANT_UNITY_TEST_${g}_NAMES)
    get_property(sources DIRECTORY PROPERTY PLIANT_UNITY_TEST_${g}_SOURCES)
    get_property(leaks DIRECTORY PROPERTY PLIANT_UNITY_TEST_${g}_LEAKS)
    get_property(libs DIRECTORY PROPERTY PLIANT_UNITY_TEST_${g}_LIBS)
    get_property(depends DIRECTORY PROPERTY PLIANT_UNITY_TEST_${g}_DEPENDS)
    list(LENGTH names count)
    if(count EQUAL 1)
      set(target ${names})
    else()
      set(target ${folder}_tests)
      if(leaks)
        string(APPEND target _ompl_leaks)
      endif()
      set(lib_names "")
      foreach(lib IN LISTS libs)  # pliant::io -> io, nlohmann_json::nlohmann_json -> nlohmann_json
        string(REGEX REPLACE "^.*::" "" lib "${lib}")
        string(REGEX REPLACE "^pliant_" "" lib "${lib}")
        list(APPEND lib_names ${lib})
      endforeach()
      list(JOIN lib_names "_" lib_suffix)
      if(NOT lib_suffix STREQUAL "" AND NOT lib_suffix STREQUAL folder)
        string(APPEND target _${lib_suffix})
      endif()
    endif()
    if(TARGET ${target})
      message(FATAL_ERROR "test/${folder}: two test groups would both be called ${target}")
    endif()
    if(depends)
      list(REMOVE_DUPLICATES depends)
    endif()
    pliant_add_test_executable(${target} ${leaks} SOURCES ${sources} LIBS ${libs} DEPENDS ${depends}
                               LABEL ${folder})
    if(count GREATER 1)
      set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${PLIANT_UNITY_TESTS_BATCH_SIZE})
    endif()
  endforeach()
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
