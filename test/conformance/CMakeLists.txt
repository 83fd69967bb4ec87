# Suites every planner and every cost model must pass.
pliant_add_test(planner_conformance_test planner_conformance_test.cc OMPL_LEAKS LIBS pliant::ompl)
# Every cost model behind the seam (rigid bodies, hybrid FCL checks, arms) and the objectives over it.
pliant_add_test(cost_model_conformance_test cost_model_conformance_test.cc LIBS pliant::app)
