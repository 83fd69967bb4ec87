# Tests of the planning layer (one executable per file unless PLIANT_UNITY_TESTS).
pliant_add_test(planning_deformation_astar_test deformation_astar_test.cc)
# RRT tree engine, T-RRT transition test, GradienT-RRT core.
pliant_add_test(planning_rrt_tree_test rrt_tree_test.cc)
pliant_add_test(planning_transition_test_test transition_test_test.cc)
pliant_add_test(planning_gradient_trrt_test gradient_trrt_test.cc)
if(PLIANT_WITH_OMPL)  # the multi-cost scene is read with pliant::io
  pliant_add_test(planning_pareto_sweep_test pareto_sweep_test.cc LIBS pliant::io)
endif()
