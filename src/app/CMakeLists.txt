# pliant::app — scenario files in, ready-to-solve OMPL problems out (rigid bodies and robots).
# The only layer above both pliant::io and pliant::ompl; the CLI and users who want "a scenario
# file in, an OMPL problem out" link it.
add_library(pliant_app
  learned_problem.cc
  probe_learning.cc
  probe_problem.cc
  robot_problem.cc
  simulation_problem.cc
  scenario_problem.cc)
add_library(pliant::app ALIAS pliant_app)
set_target_properties(pliant_app PROPERTIES EXPORT_NAME app OUTPUT_NAME pliant_app)
target_link_libraries(pliant_app PUBLIC pliant_ompl pliant_io pliant_collision)
pliant_set_warnings(pliant_app)
