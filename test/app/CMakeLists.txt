# Tests of the app layer: scenario files in, OMPL problems out.
# Rigid-body scenarios: objectives, path reports, bad input.
pliant_add_test(app_scenario_problem_test scenario_problem_test.cc LIBS pliant::app)
# The Panda soft-reach robot scenario (shared data; skips when absent).
pliant_add_test(app_robot_problem_test robot_problem_test.cc LIBS pliant::app)
# The motion validator and every objective agree on which motions exist (random motions).
pliant_add_test(app_motion_cost_consistency_test motion_cost_consistency_test.cc LIBS pliant::app)
# Scenario files to contact simulators (the Panda scene needs the shared data; skips when absent).
pliant_add_test(app_simulation_problem_test simulation_problem_test.cc LIBS pliant::app)
# Sensitivity-ensemble files in scenarios: scaling, id checks, the learned objective, path risk.
pliant_add_test(app_learned_problem_test learned_problem_test.cc LIBS pliant::app)
