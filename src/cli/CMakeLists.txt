# The `pliant` command-line tool (CLI11 and nlohmann-json are header-only Debian packages).
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
# Command-line value parsing, a library of its own so that test/cli can unit-test it.
add_library(pliant_cli_command_line STATIC command_line.cc)
target_include_directories(pliant_cli_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pliant_cli_command_line PUBLIC pliant::pliant CLI11::CLI11)
pliant_set_warnings(pliant_cli_command_line)

add_executable(pliant_cli main.cc plan_command.cc plan_run.cc info_command.cc cli_support.cc scene_drawing.cc
  pareto_command.cc calibrate_command.cc
  bench_command.cc bench_run_command.cc
  validate_command.cc voxelize_command.cc simulate_command.cc
  learn_command.cc demonstration_folder.cc learning_drawing.cc learned_plan.cc)
set_target_properties(pliant_cli PROPERTIES OUTPUT_NAME pliant RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(pliant_cli PRIVATE pliant_cli_command_line pliant::app CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(pliant_cli PRIVATE PLIANT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
pliant_set_warnings(pliant_cli)
install(TARGETS pliant_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `pliant plan` on robot scenarios ([pliant.robot]).
target_sources(pliant_cli PRIVATE robot_plan.cc)
