cmake_minimum_required(VERSION 3.16)
project(pliant VERSION 0.1.0 LANGUAGES CXX)

string(COMPARE EQUAL "${CMAKE_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}" PLIANT_IS_TOP_LEVEL)
option(PLIANT_BUILD_TESTS "Build the test suite" ${PLIANT_IS_TOP_LEVEL})
option(PLIANT_BUILD_BENCHMARKS "Build the Google Benchmark targets (needs FCL)" ${PLIANT_IS_TOP_LEVEL})
option(PLIANT_BUILD_EXAMPLES "Build the examples" ${PLIANT_IS_TOP_LEVEL})
option(PLIANT_WITH_OMPL "Build pliant::ompl, pliant::io and the pliant tool" ON)
option(PLIANT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PLIANT_BUILD_FUZZERS "Build libFuzzer targets for our file readers (clang; implies ASan+UBSan)" OFF)
option(PLIANT_UNITY_LIBRARIES "Unity-build the libraries and the pliant tool (scripts/sanitize.sh)" OFF)
option(PLIANT_UNITY_TESTS "Build each test folder's files as shared unity-built executables (scripts/sanitize.sh)" OFF)
set(PLIANT_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Third-party data (OMPL.app problems, robot URDFs) used by optional tests; they skip when absent")

if(PLIANT_IS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(PliantWarnings)

if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
endif()
find_package(Threads REQUIRED)

# pliant::pliant — the header-mostly layers core .. learning (Eigen; NLopt privately): their headers
# plus pliant::core and pliant::learning, the compiled non-template code (below).
add_library(pliant INTERFACE)
add_library(pliant::pliant ALIAS pliant)
target_compile_features(pliant INTERFACE cxx_std_17)
target_include_directories(pliant INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pliant INTERFACE Eigen3::Eigen Threads::Threads)
set(PLIANT_EXPORTED_TARGETS pliant)

# Sanitizers (scripts/sanitize.sh, docs/conventions.md "Sanitizers and fuzzing"): every target is
# built with ASan + UBSan, and every report is fatal. Release flags are untouched.
if(PLIANT_BUILD_FUZZERS)
  set(PLIANT_SANITIZE ON)
endif()
if(PLIANT_SANITIZE)
  set(PLIANT_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${PLIANT_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(PLIANT_SANITIZE=1)  # e.g. no RLIMIT_AS (ASan's shadow), longer test time caps
endif()

# pliant::core — the compiled, non-template part of the layers core .. sim (docs/architecture.md
# "Compiled core"): the EDT driver; DeformationCostModel's construction, contacts, broad phase and
# state-cost loops (the hot per-point kernels are always-inline templates instantiated here);
# path costs; calibration; kinematic-tree building; mesh voxelization; the lattice A* search;
# the simulator's surface-normal grid and contact simulator.
# Templates stay in the headers. pliant::pliant links it, so users still
# link only pliant::pliant. Defined after the sanitizer flags, which it must get too.
add_library(pliant_core
  src/grid/distance_transform.cc
  src/grid/grid_geometry.cc
  src/grid/signed_distance_field.cc
  src/deform/body_sphere_tree.cc
  src/deform/calibration.cc
  src/deform/cell_transform.cc
  src/deform/clearance_field.cc
  src/deform/deformation_cost_model.cc
  src/deform/material_shape.cc
  src/deform/object_sensitivities.cc
  src/deform/object_surfaces.cc
  src/deform/path_cost.cc
  src/deform/point_body.cc
  src/deform/state_cost_kernel.cc
  # Only its target("avx2") functions are AVX2 and they run after a CPU check: the file gets
  # no -mavx2, and no -march flag reaches the exported interface.
  src/deform/state_cost_kernel_avx2.cc
  src/deform/voxel_topology.cc
  src/model/cost_model.cc
  src/model/kinematic_tree.cc
  src/model/smallest_point_cost.cc
  src/model/voxelize.cc
  src/planning/deformation_astar.cc
  src/sim/contact_simulator.cc
  src/sim/convex_region_grid.cc
  src/sim/surface_normal_grid.cc)
# The learning layer's compiled code (probe task, trajectory features, PIIRL) is pliant::learning,
# src/learning/CMakeLists.txt: it alone needs NLopt.
add_library(pliant::core ALIAS pliant_core)
set_target_properties(pliant_core PROPERTIES EXPORT_NAME core OUTPUT_NAME pliant_core)
target_compile_features(pliant_core PUBLIC cxx_std_17)
target_include_directories(pliant_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pliant_core PUBLIC Eigen3::Eigen Threads::Threads)
pliant_set_warnings(pliant_core)
target_link_libraries(pliant INTERFACE pliant_core)
list(APPEND PLIANT_EXPORTED_TARGETS pliant_core)

add_subdirectory(src/learning)  # pliant::learning — learning sensitivities (NLopt, PRIVATE)
target_link_libraries(pliant INTERFACE pliant_learning)
list(APPEND PLIANT_EXPORTED_TARGETS pliant_learning)

if(PLIANT_WITH_OMPL)
  include(PliantFindOmpl)

  add_subdirectory(src/collision)   # pliant::collision — exact rigid checks (FCL)
  add_subdirectory(src/io)          # pliant::io — scenario and configuration files
  if(PLIANT_BUILD_FUZZERS)  # coverage feedback for the readers the fuzzers drive (test/fuzz)
    target_compile_options(pliant_io PRIVATE -fsanitize=fuzzer-no-link)
  endif()
  add_subdirectory(src/ompl_bridge) # pliant::ompl — the OMPL seams
  add_subdirectory(src/app)         # pliant::app — scenario files → OMPL problems
  list(APPEND PLIANT_EXPORTED_TARGETS pliant_collision pliant_io pliant_ompl pliant_ompl_dep pliant_app)
  add_subdirectory(src/cli)
  if(PLIANT_UNITY_LIBRARIES)  # far less instrumented template code to compile in sanitizer builds
    set_target_properties(pliant_core pliant_learning pliant_collision pliant_io pliant_ompl pliant_app pliant_cli
                          PROPERTIES UNITY_BUILD ON)
    # Its target("avx2") functions stay in a translation unit of their own.
    set_source_files_properties(src/deform/state_cost_kernel_avx2.cc PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  endif()
endif()

if(PLIANT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(PLIANT_BUILD_FUZZERS AND PLIANT_WITH_OMPL)
  add_subdirectory(test/fuzz)  # after enable_testing(): it adds the seed-regression tests
endif()
if(PLIANT_BUILD_BENCHMARKS)
  add_subdirectory(test/benchmarks)
endif()
if(PLIANT_BUILD_EXAMPLES AND PLIANT_WITH_OMPL)
  add_subdirectory(examples)
endif()

# Install and export: find_package(pliant CONFIG REQUIRED) from an install prefix.
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/pliant)
install(DIRECTORY data/benchmarks DESTINATION ${CMAKE_INSTALL_DATADIR}/pliant)  # refer to ../scenarios
install(TARGETS ${PLIANT_EXPORTED_TARGETS} EXPORT pliantTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT pliantTargets NAMESPACE pliant:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pliant)
configure_package_config_file(cmake/pliantConfig.cmake.in ${PROJECT_BINARY_DIR}/pliantConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pliant)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/pliantConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/pliantConfig.cmake ${PROJECT_BINARY_DIR}/pliantConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pliant)
