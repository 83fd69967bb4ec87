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

# pliant_add_plain_benchmark(NAME source.cc [DEFINES def...]): a plain executable (its own main,
# no Google Benchmark) on pliant::app, for whole-planner comparisons.
function(pliant_add_plain_benchmark name source)
  cmake_parse_arguments(ARG "" "" "DEFINES" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE pliant::app)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  pliant_set_warnings(${name})
endfunction()

pliant_add_benchmark(cost_kernel_benchmark cost_kernel_benchmark.cc)
pliant_add_benchmark(fcl_comparison_benchmark fcl_comparison_benchmark.cc LIBS fcl octomap)
pliant_add_benchmark(sdf_build_benchmark sdf_build_benchmark.cc)
pliant_add_benchmark(piirl_benchmark piirl_benchmark.cc)  # PIIRL's learning time per update

# Against Bullet soft bodies (docs/benchmarks.md). Bullet is optional and used by this target
# only, never by the library; it also needs pliant::ompl for the planned path.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(BULLET QUIET IMPORTED_TARGET bullet)
endif()
if(BULLET_FOUND AND PLIANT_WITH_OMPL)
  pliant_add_benchmark(bullet_comparison_benchmark bullet_comparison_benchmark.cc LIBS PkgConfig::BULLET pliant::app)
  target_include_directories(bullet_comparison_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_definitions(bullet_comparison_benchmark PRIVATE
    PLIANT_CUBE_WALL_CFG="${PROJECT_SOURCE_DIR}/data/scenarios/cube_wall.cfg")
  message(STATUS "bullet_comparison_benchmark: Bullet ${BULLET_VERSION}")
  # The contact simulator: speed, thread speed-up, and the peg against a Bullet rigid body.
  pliant_add_plain_benchmark(sim_benchmark sim_benchmark.cc
                             DEFINES PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                     PLIANT_SHARED_DATA_DIR="${PLIANT_SHARED_DATA_DIR}")
  target_link_libraries(sim_benchmark PRIVATE PkgConfig::BULLET)
else()
  message(STATUS "bullet_comparison_benchmark not built (needs pkg-config 'bullet', libbullet-dev, and PLIANT_WITH_OMPL)")
endif()

# Mesh voxelization on the OMPL.app environments (needs pliant::io for the Collada loader; the
# meshes come from PLIANT_SHARED_DATA_DIR and absent ones are skipped).
if(PLIANT_WITH_OMPL)
  pliant_add_benchmark(voxelize_benchmark voxelize_benchmark.cc LIBS pliant::io)
  pliant_add_benchmark(urdf_load_benchmark urdf_load_benchmark.cc LIBS pliant::io)  # 100 000-link chains
  target_compile_definitions(voxelize_benchmark PRIVATE PLIANT_SHARED_DATA_DIR="${PLIANT_SHARED_DATA_DIR}")
endif()

# The 101-weight A* Pareto sweep of the triple wall (header-only planning layer).
pliant_add_benchmark(pareto_sweep_benchmark pareto_sweep_benchmark.cc)
target_include_directories(pareto_sweep_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)

# Whole-arm Panda cost vs fcl::collide of its seven link meshes (shared data; docs/benchmarks.md).
if(PLIANT_WITH_OMPL)
  pliant_add_benchmark(panda_cost_benchmark panda_cost_benchmark.cc LIBS pliant::io fcl)
  target_include_directories(panda_cost_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
  target_compile_definitions(panda_cost_benchmark PRIVATE PLIANT_SHARED_DATA_DIR="${PLIANT_SHARED_DATA_DIR}"
    PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# Voxel checker vs exact FCL on the OMPL.app problems (solved rates side by side, FCL re-check of
# the voxel checker's paths). A plain executable; meshes from PLIANT_SHARED_DATA_DIR.
if(PLIANT_WITH_OMPL)
  pliant_add_plain_benchmark(omplapp_checker_benchmark omplapp_checker_benchmark.cc
                             DEFINES PLIANT_SHARED_DATA_DIR="${PLIANT_SHARED_DATA_DIR}")
endif()

# checkMotion against each objective's motionCost on RRT*'s motions (docs/benchmarks.md).
if(PLIANT_WITH_OMPL)
  pliant_add_plain_benchmark(motion_cost_benchmark motion_cost_benchmark.cc
                             DEFINES PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# GradienT-RRT vs stock T-RRT on the Panda soft-reach scenario (shared data; docs/benchmarks.md).
if(PLIANT_WITH_OMPL)
  pliant_add_plain_benchmark(panda_planner_benchmark panda_planner_benchmark.cc
                             DEFINES PLIANT_SHARED_DATA_DIR="${PLIANT_SHARED_DATA_DIR}"
                                     PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# Puncture checks per second: a probe carving a soft cube (plain executable, pliant::pliant only).
add_executable(puncture_benchmark puncture_benchmark.cc)
target_link_libraries(puncture_benchmark PRIVATE pliant::pliant)
pliant_set_warnings(puncture_benchmark)

# LearnedDeformationObjective vs the weighted swept-once objective, per motion (docs/benchmarks.md).
if(PLIANT_WITH_OMPL)
  pliant_add_plain_benchmark(learned_objective_benchmark learned_objective_benchmark.cc
                             DEFINES PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# The learning study (issue 12): active against random task choice over seeds (docs/benchmarks.md).
if(PLIANT_WITH_OMPL)
  pliant_add_plain_benchmark(learning_study learning_study.cc
                             DEFINES PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # Planning with the recovered sensitivities: thesis Table 4.1 and Fig. 4.6 (docs/benchmarks.md).
  pliant_add_plain_benchmark(learning_planning_study learning_planning_study.cc
                             DEFINES PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()
