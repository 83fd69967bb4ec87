# Suites every planner (and later every cost model) must pass.
pliant_add_test(planner_conformance_test planner_conformance_test.cc LIBS pliant::ompl)
