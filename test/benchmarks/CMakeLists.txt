# Google Benchmark targets (never run by ctest). Commands and figures: docs/benchmarks.md.
find_package(benchmark REQUIRED)
find_package(fcl REQUIRED)      # Debian's FCL 0.7 config also finds octomap (FCL_HAVE_OCTOMAP)
find_package(octomap REQUIRED)  # octomap::OcTree is used directly by fcl_comparison_benchmark

# pliant_add_benchmark(NAME source.cc [LIBS lib...]): one Google Benchmark executable.
function(pliant_add_benchmark name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE pliant::pliant benchmark::benchmark ${ARG_LIBS})
  pliant_set_warnings(${name})
endfunction()

pliant_add_benchmark(cost_kernel_benchmark cost_kernel_benchmark.cc)
pliant_add_benchmark(fcl_comparison_benchmark fcl_comparison_benchmark.cc LIBS fcl octomap)
pliant_add_benchmark(sdf_build_benchmark sdf_build_benchmark.cc)
