# pliant::collision — exact rigid checks with FCL (PRIVATE: no FCL type in a public header).
# Debian's FCL 0.7 CMake config defines the target `fcl` (it brings libccd and octomap).
find_package(fcl REQUIRED CONFIG)
add_library(pliant_collision
  articulated_collision_checker.cc
  hybrid_cost_model.cc
  mesh_collision_checker.cc)
add_library(pliant::collision ALIAS pliant_collision)
set_target_properties(pliant_collision PROPERTIES EXPORT_NAME collision OUTPUT_NAME pliant_collision)
target_link_libraries(pliant_collision PUBLIC pliant PRIVATE fcl)
pliant_set_warnings(pliant_collision)
