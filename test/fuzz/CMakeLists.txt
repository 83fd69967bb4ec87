# libFuzzer targets for pliant's own file readers (-DPLIANT_BUILD_FUZZERS=ON, clang only).
# scripts/sanitize.sh runs each for a fixed time on a copy of its seeds (CI does, too):
#   scenario_fuzzer         seeds: data/scenarios/*.cfg, test/data/scenarios/*.cfg
#   grid_file_fuzzer        seeds: test/fuzz/seeds/*.pgrid, test/data/broken/*.pgrid
#   urdf_fuzzer             seeds: test/data/urdf/*.urdf, test/data/urdf/broken/*.urdf
#   calibration_csv_fuzzer  seeds: test/fuzz/seeds/*.csv
#   mesh_precheck_fuzzer    seeds: test/data/meshes/*.ply, *.dae, test/data/broken/*.ply
set(PLIANT_FUZZERS scenario_fuzzer grid_file_fuzzer urdf_fuzzer calibration_csv_fuzzer mesh_precheck_fuzzer)
foreach(name ${PLIANT_FUZZERS})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE pliant::io)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
# The mesh pre-checks are pliant_io internals (src/io/ply_header.h, xml_depth.h).
target_include_directories(mesh_precheck_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/src/io)

# Regression: every seed once, as a ctest test (libFuzzer runs the files it is given and exits).
if(PLIANT_BUILD_TESTS)
  file(GLOB scenario_seeds ${PROJECT_SOURCE_DIR}/data/scenarios/*.cfg ${PROJECT_SOURCE_DIR}/test/data/scenarios/*.cfg)
  file(GLOB grid_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.pgrid ${PROJECT_SOURCE_DIR}/test/data/broken/*.pgrid)
  file(GLOB urdf_seeds ${PROJECT_SOURCE_DIR}/test/data/urdf/*.urdf ${PROJECT_SOURCE_DIR}/test/data/urdf/broken/*.urdf)
  file(GLOB csv_seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds/*.csv)
  file(GLOB mesh_seeds ${PROJECT_SOURCE_DIR}/test/data/meshes/*.ply ${PROJECT_SOURCE_DIR}/test/data/meshes/*.dae
       ${PROJECT_SOURCE_DIR}/test/data/broken/*.ply)
  add_test(NAME scenario_fuzzer_seeds COMMAND scenario_fuzzer ${scenario_seeds})
  add_test(NAME grid_file_fuzzer_seeds COMMAND grid_file_fuzzer ${grid_seeds})
  add_test(NAME urdf_fuzzer_seeds COMMAND urdf_fuzzer ${urdf_seeds})
  add_test(NAME calibration_csv_fuzzer_seeds COMMAND calibration_csv_fuzzer ${csv_seeds})
  add_test(NAME mesh_precheck_fuzzer_seeds COMMAND mesh_precheck_fuzzer ${mesh_seeds})
  set_tests_properties(scenario_fuzzer_seeds grid_file_fuzzer_seeds urdf_fuzzer_seeds calibration_csv_fuzzer_seeds
                       mesh_precheck_fuzzer_seeds PROPERTIES LABELS fuzz)
endif()
