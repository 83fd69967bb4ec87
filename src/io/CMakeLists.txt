add_library(pliant_io
  benchmark_config.cc
  atomic_file.cc
  benchmark_log.cc
  calibration_samples.cc
  csv_table.cc
  demonstration_file.cc  # issue 12: demonstrations as files
  headed_text_reader.cc  # the line reader of the versioned text formats (.demo, .ens)
  velocity_samples.cc
  ini_file.cc
  input_file.cc
  scenario.cc
  scenario_problem.cc
  scenario_simulation.cc
  sensitivity_ensemble_file.cc  # issue 12: learned sensitivities as files
  probe_task_section.cc  # [pliant.probe], issue 12
  xml_depth.cc)
add_library(pliant::io ALIAS pliant_io)
set_target_properties(pliant_io PROPERTIES EXPORT_NAME io OUTPUT_NAME pliant_io)
target_link_libraries(pliant_io PUBLIC pliant)
pliant_set_warnings(pliant_io)

# URDF robots (urdfdom stays PRIVATE: no urdfdom type in a public header). Debian's urdfdom
# CMake config defines urdfdom::urdfdom_model; without it, fall back to pkg-config.
target_sources(pliant_io PRIVATE robot_loader.cc)
find_package(urdfdom QUIET CONFIG)
if(TARGET urdfdom::urdfdom_model)
  target_link_libraries(pliant_io PRIVATE urdfdom::urdfdom_model)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PLIANT_URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
  target_link_libraries(pliant_io PRIVATE PkgConfig::PLIANT_URDFDOM)
endif()

# Meshes and grid files (assimp stays PRIVATE: no assimp type in a public header). Debian's
# assimp 5.2 CMake config defines assimp::assimp (it needs draco's config, also installed);
# without it, fall back to pkg-config.
target_sources(pliant_io PRIVATE mesh_loader.cc ply_header.cc grid_file.cc)
target_sources(pliant_io PRIVATE scenario_meshes.cc)  # OMPL.app robot/world meshes in scenarios
find_package(assimp QUIET CONFIG)
if(TARGET assimp::assimp)
  target_link_libraries(pliant_io PRIVATE assimp::assimp)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(PLIANT_ASSIMP REQUIRED IMPORTED_TARGET assimp)
  target_link_libraries(pliant_io PRIVATE PkgConfig::PLIANT_ASSIMP)
endif()

# Robot scenarios: a URDF arm with per-link mesh point bodies in a box environment.
target_sources(pliant_io PRIVATE robot_scenario.cc)

# Every file a scenario names, read once (rigid-body and robot scenarios).
target_sources(pliant_io PRIVATE scenario_assets.cc)
