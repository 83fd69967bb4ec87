# Unit tests of the command-line value parsing (src/cli/command_line.h).
pliant_add_test(cli_command_line_test command_line_test.cc LIBS pliant_cli_command_line)
# End-to-end tests of the pliant executable.
find_package(nlohmann_json 3 CONFIG REQUIRED)
pliant_add_test(pliant_cli_test pliant_cli_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(pliant_cli_test pliant_cli)
pliant_add_test(voxelize_cli_test voxelize_cli_test.cc LIBS pliant::io nlohmann_json::nlohmann_json)
add_dependencies(voxelize_cli_test pliant_cli)
pliant_add_test(pareto_cli_test pareto_cli_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(pareto_cli_test pliant_cli)
pliant_add_test(pliant_bench_test pliant_bench_test.cc LIBS pliant::io)
add_dependencies(pliant_bench_test pliant_cli)
pliant_add_test(validate_cli_test validate_cli_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(validate_cli_test pliant_cli)
