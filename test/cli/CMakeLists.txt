# End-to-end tests of the pliant executable.
find_package(nlohmann_json 3 CONFIG REQUIRED)
pliant_add_test(pliant_cli_test pliant_cli_test.cc LIBS nlohmann_json::nlohmann_json)
add_dependencies(pliant_cli_test pliant_cli)
