# Tests of the core layer (one executable per file unless PLIANT_UNITY_TESTS).
pliant_add_test(core_error_test error_test.cc)
pliant_add_test(core_parallel_for_test parallel_for_test.cc)
pliant_add_test(core_random_test random_test.cc)
pliant_add_test(core_number_parser_test number_parser_test.cc)
