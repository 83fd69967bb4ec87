add_library(pliant_io
  ini_file.cc
  scenario.cc
  scenario_problem.cc)
add_library(pliant::io ALIAS pliant_io)
set_target_properties(pliant_io PROPERTIES EXPORT_NAME io OUTPUT_NAME pliant_io)
target_link_libraries(pliant_io PUBLIC pliant)
pliant_set_warnings(pliant_io)
