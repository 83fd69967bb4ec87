# Tests of the model layer (one executable per file unless PLIANT_UNITY_TESTS; header-only, Eigen only).
pliant_add_test(model_triangle_mesh_test triangle_mesh_test.cc)
pliant_add_test(model_voxelize_test voxelize_test.cc)
pliant_add_test(model_kinematic_tree_test kinematic_tree_test.cc)
pliant_add_test(model_articulated_cost_model_test articulated_cost_model_test.cc)
pliant_add_test(model_shape_mesh_test shape_mesh_test.cc)
pliant_add_test(model_smallest_point_cost_test smallest_point_cost_test.cc)
