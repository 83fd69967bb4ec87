add_library(pliant_ompl
  deformation_motion_validator.cc
  deformation_objectives.cc
  deformation_validity_checker.cc
  contact_state_propagator.cc
  motion_sampler.cc
  objective_kind.cc
  path_report.cc
  planner_registry.cc
  planning_query.cc
  rigid_body_space.cc
  state_cost_model.cc)
add_library(pliant::ompl ALIAS pliant_ompl)
set_target_properties(pliant_ompl PROPERTIES EXPORT_NAME ompl OUTPUT_NAME pliant_ompl)
# OMPL types appear in this layer's public headers by design (it is the OMPL seam). It reads
# no files: scenario files become problems in pliant::app.
target_link_libraries(pliant_ompl PUBLIC pliant pliant_collision pliant_ompl_dep)
pliant_set_warnings(pliant_ompl)

# Pareto-weighted lattice A* planner.
target_sources(pliant_ompl PRIVATE deformation_astar_planner.cc)

# GradienT-RRT planner.
target_sources(pliant_ompl PRIVATE gradient_trrt_planner.cc)

# Joint space of a kinematic tree (R^n with joint limits, SO(2) for continuous joints), and its
# reach-weighted distance.
target_sources(pliant_ompl PRIVATE joint_space.cc weighted_real_vector_state_space.cc)

# Swept-once objective over a learned sensitivity ensemble (mean, worst case, CVaR).
target_sources(pliant_ompl PRIVATE learned_deformation_objective.cc)
# Probe insertion (thesis ch. 4): goal region, puncture validity, path-dependent motion
# validation with a store of carved surfaces, and the wrapping planner.
target_sources(pliant_ompl PRIVATE
  probe_goal_region.cc
  probe_insertion_planner.cc
  probe_model.cc
  puncture_motion_validator.cc
  puncture_validity_checker.cc
  surface_store.cc)
