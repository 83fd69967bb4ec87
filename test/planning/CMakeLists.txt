# Tests of the planning layer (one executable per file).
pliant_add_test(planning_deformation_astar_test deformation_astar_test.cc)
