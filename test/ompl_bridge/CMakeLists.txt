# Tests of the ompl_bridge layer (one executable per file unless PLIANT_UNITY_TESTS; gtest_discover_tests runs every
# case in its own process, so each case's ompl::RNG::setSeed at start-up is honoured).
foreach(name
    rigid_body_space_test
    motion_sampler_test
    deformation_validity_checker_test
    deformation_motion_validator_test
    deformation_objectives_test
    learned_deformation_objective_test
    motion_cost_cache_test
    deformation_astar_planner_test)
  pliant_add_test(ompl_bridge_${name} ${name}.cc LIBS pliant::ompl)
endforeach()
# They seed OMPL's process-wide RNG in a static initialiser, before any OMPL RNG exists: in an
# executable shared with other files, another file's seed could win (PLIANT_UNITY_TESTS).
foreach(name stock_planners_test route_test threads_test)
  pliant_add_test(ompl_bridge_${name} ${name}.cc OWN_EXECUTABLE LIBS pliant::ompl)
endforeach()
# Allocates and solves with every registered planner (LazyPRM*, SST, SORRT* leak in OMPL 1.5.2).
pliant_add_test(ompl_bridge_planner_registry_test planner_registry_test.cc OMPL_LEAKS LIBS pliant::ompl)

# GradienT-RRT planner.
pliant_add_test(ompl_bridge_gradient_trrt_planner_test gradient_trrt_planner_test.cc LIBS pliant::app)

# Joint space of a kinematic tree.
pliant_add_test(ompl_bridge_joint_space_test joint_space_test.cc LIBS pliant::ompl)

# The deformable OMPL.app Easy variant: paths trade deformation for length as p falls (shared
# data; skips when absent).
pliant_add_test(ompl_bridge_easy_soft_wall_test easy_soft_wall_test.cc OMPL_LEAKS LIBS pliant::app)

# Exact rigid checks of articulated robots (self-collision, rigid shapes) through the checker.
pliant_add_test(ompl_bridge_robot_validity_test robot_validity_test.cc LIBS pliant::app)

# The simulator as OMPL's control seam (reads the peg_in_hole scenario through pliant::io).
pliant_add_test(ompl_bridge_contact_state_propagator_test contact_state_propagator_test.cc OMPL_LEAKS LIBS pliant::app)

# Probe insertion (thesis ch. 4): goal region, puncture validity and path-dependent motion
# validation on a synthetic slab-and-block scene; the planner also on probe_insertion.cfg.
foreach(name
    probe_goal_region_test
    puncture_validity_checker_test
    puncture_motion_validator_test
    surface_store_test)
  pliant_add_test(ompl_bridge_${name} ${name}.cc LIBS pliant::ompl)
endforeach()
pliant_add_test(ompl_bridge_probe_insertion_planner_test probe_insertion_planner_test.cc LIBS pliant::app)
