# Tests of the sim layer (one executable per file).
pliant_add_test(sim_actuation_noise_test actuation_noise_test.cc)
pliant_add_test(sim_pid_controller_test pid_controller_test.cc)
pliant_add_test(sim_surface_normal_grid_test surface_normal_grid_test.cc)
pliant_add_test(sim_contact_simulator_test contact_simulator_test.cc)
