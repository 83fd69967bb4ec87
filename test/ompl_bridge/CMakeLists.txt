# Tests of the ompl_bridge layer (one executable per file; gtest_discover_tests runs every
# case in its own process, so each case's ompl::RNG::setSeed at start-up is honoured).
foreach(name
    rigid_body_space_test
    motion_sampler_test
    deformation_validity_checker_test
    deformation_motion_validator_test
    deformation_objectives_test
    planner_registry_test
    stock_planners_test
    route_test
    threads_test
    scenario_problem_test
    deformation_astar_planner_test)
  pliant_add_test(ompl_bridge_${name} ${name}.cc LIBS pliant::ompl)
endforeach()
