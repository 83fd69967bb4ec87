# Tests of the collision layer (exact FCL checks and the hybrid cost model).
pliant_add_test(mesh_collision_checker_test mesh_collision_checker_test.cc LIBS pliant::collision)
pliant_add_test(hybrid_cost_model_test hybrid_cost_model_test.cc LIBS pliant::collision)
# Exact self- and environment collision of articulated robots (loads a URDF fixture).
pliant_add_test(articulated_collision_checker_test articulated_collision_checker_test.cc LIBS pliant::collision pliant::io)
