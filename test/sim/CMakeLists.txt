# Tests of the sim layer (one executable per file).
pliant_add_test(sim_actuation_noise_test actuation_noise_test.cc)
pliant_add_test(sim_pid_controller_test pid_controller_test.cc)
