# Tests of the io layer (one executable per file unless PLIANT_UNITY_TESTS).
pliant_add_test(ini_file_test ini_file_test.cc LIBS pliant::io)
pliant_add_test(scenario_test scenario_test.cc LIBS pliant::io)
pliant_add_test(scenario_files_test scenario_files_test.cc LIBS pliant::io)
pliant_add_test(mesh_loader_test mesh_loader_test.cc LIBS pliant::io)
pliant_add_test(atomic_file_test atomic_file_test.cc LIBS pliant::io)
pliant_add_test(grid_file_test grid_file_test.cc LIBS pliant::io)
pliant_add_test(benchmark_config_test benchmark_config_test.cc LIBS pliant::io)
pliant_add_test(benchmark_log_test benchmark_log_test.cc LIBS pliant::io)
pliant_add_test(calibration_samples_test calibration_samples_test.cc LIBS pliant::io)
pliant_add_test(velocity_samples_test velocity_samples_test.cc LIBS pliant::io)
pliant_add_test(robot_loader_test robot_loader_test.cc LIBS pliant::io)
pliant_add_test(omplapp_scenario_test omplapp_scenario_test.cc LIBS pliant::io)
pliant_add_test(robot_scenario_test robot_scenario_test.cc LIBS pliant::io)
pliant_add_test(scenario_simulation_test scenario_simulation_test.cc LIBS pliant::io)
pliant_add_test(demonstration_file_test demonstration_file_test.cc LIBS pliant::io)  # issue 12
pliant_add_test(sensitivity_ensemble_file_test sensitivity_ensemble_file_test.cc LIBS pliant::io)  # issue 12
