# libFuzzer targets for pliant's own file readers (-DPLIANT_BUILD_FUZZERS=ON, clang only).
# scripts/sanitize.sh runs each for a fixed time on a copy of its seeds (CI does, too):
#   scenario_fuzzer   seeds: data/scenarios/*.cfg, test/data/scenarios/*.cfg
#   grid_file_fuzzer  seeds: test/fuzz/seeds/*.pgrid, test/data/broken/*.pgrid
foreach(name scenario_fuzzer grid_file_fuzzer)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE pliant::io)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()

# Regression: every seed once, as a ctest test (libFuzzer runs the files it is given and exits).
if(PLIANT_BUILD_TESTS)
  file(GLOB scenario_seeds ${PROJECT_SOURCE_DIR}/data/scenarios/*.cfg ${PROJECT_SOURCE_DIR}/test/data/scenarios/*.cfg)
  file(GLOB grid_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.pgrid ${PROJECT_SOURCE_DIR}/test/data/broken/*.pgrid)
  add_test(NAME scenario_fuzzer_seeds COMMAND scenario_fuzzer ${scenario_seeds})
  add_test(NAME grid_file_fuzzer_seeds COMMAND grid_file_fuzzer ${grid_seeds})
  set_tests_properties(scenario_fuzzer_seeds grid_file_fuzzer_seeds PROPERTIES LABELS fuzz)
endif()
