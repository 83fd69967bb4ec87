add_library(pliant_ompl
  deformation_motion_validator.cc
  deformation_objectives.cc
  deformation_validity_checker.cc
  motion_sampler.cc
  planner_registry.cc
  rigid_body_space.cc
  state_cost_model.cc)
add_library(pliant::ompl ALIAS pliant_ompl)
set_target_properties(pliant_ompl PROPERTIES EXPORT_NAME ompl OUTPUT_NAME pliant_ompl)
# OMPL types appear in this layer's public headers by design (it is the OMPL seam).
target_link_libraries(pliant_ompl PUBLIC pliant pliant_io pliant_collision pliant_ompl_dep)
pliant_set_warnings(pliant_ompl)

# Scenario → OMPL problem (uses pliant::io): rigid bodies and robot scenarios.
target_sources(pliant_ompl PRIVATE scenario_problem.cc robot_problem.cc)

# Pareto-weighted lattice A* planner.
target_sources(pliant_ompl PRIVATE deformation_astar_planner.cc)

# GradienT-RRT planner.
target_sources(pliant_ompl PRIVATE gradient_trrt_planner.cc)

# Joint space of a kinematic tree (R^n with joint limits, SO(2) for continuous joints).
target_sources(pliant_ompl PRIVATE joint_space.cc)
