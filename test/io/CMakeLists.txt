# Tests of the io layer (one executable per file).
pliant_add_test(ini_file_test ini_file_test.cc LIBS pliant::io)
pliant_add_test(scenario_test scenario_test.cc LIBS pliant::io)
pliant_add_test(scenario_files_test scenario_files_test.cc LIBS pliant::io)
