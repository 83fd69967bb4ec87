# Unit tests of the command-line value parsing (src/cli/command_line.h).
pliant_add_test(cli_command_line_test command_line_test.cc LIBS pliant_cli_command_line)
# End-to-end tests of the pliant executable.
find_package(nlohmann_json 3 CONFIG REQUIRED)
pliant_add_test(pliant_cli_test pliant_cli_test.cc OMPL_LEAKS LIBS nlohmann_json::nlohmann_json DEPENDS pliant_cli)
pliant_add_test(voxelize_cli_test voxelize_cli_test.cc LIBS pliant::io nlohmann_json::nlohmann_json DEPENDS pliant_cli)
pliant_add_test(pareto_cli_test pareto_cli_test.cc LIBS nlohmann_json::nlohmann_json DEPENDS pliant_cli)
pliant_add_test(pliant_bench_test pliant_bench_test.cc LIBS pliant::io DEPENDS pliant_cli)
pliant_add_test(validate_cli_test validate_cli_test.cc LIBS nlohmann_json::nlohmann_json DEPENDS pliant_cli)
pliant_add_test(simulate_cli_test simulate_cli_test.cc LIBS nlohmann_json::nlohmann_json DEPENDS pliant_cli)
pliant_add_test(learn_cli_test learn_cli_test.cc LIBS nlohmann_json::nlohmann_json DEPENDS pliant_cli)
pliant_add_test(learned_plan_cli_test learned_plan_cli_test.cc LIBS nlohmann_json::nlohmann_json DEPENDS pliant_cli)

# The hostile-input corpus (test/data/hostile/make_hostile.py writes it into the build tree and
# runs pliant on every case; docs/limits.md). Sanitizer builds reserve terabytes of shadow memory,
# so no address-space limit there.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  set(hostile_memory_flag "")
  if(PLIANT_SANITIZE)
    set(hostile_memory_flag --no-memory-limit)
  endif()
  add_test(NAME hostile_inputs
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/test/data/hostile/make_hostile.py
                   --pliant $<TARGET_FILE:pliant_cli> --fixtures ${PROJECT_SOURCE_DIR}/test/data
                   --work ${CMAKE_CURRENT_BINARY_DIR}/hostile ${hostile_memory_flag})
else()
  message(STATUS "hostile_inputs test not added: no Python 3 interpreter")
endif()
