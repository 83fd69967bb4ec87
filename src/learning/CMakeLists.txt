# pliant::learning — the compiled part of the learning layer (thesis ch. 4, issue 12): the
# probe-insertion task, per-time-step trajectory features, PIIRL with its bootstrap, samples
# around demonstrations, the task generator, the pair rule and the active-learning loop.
# NLopt (Debian libnlopt-dev) is PRIVATE: no nlopt type appears in a public header.
# pliant::pliant links it, so users still link only pliant::pliant.
find_package(NLopt CONFIG REQUIRED)
add_library(pliant_learning
  probe_task.cc
  trajectory_features.cc
  piirl.cc
  piirl_bootstrap.cc
  demonstration_sampler.cc
  pair_selection.cc
  task_generator.cc
  sensitivity_learner.cc
  active_learning.cc
  insertion_demonstrator.cc
  sensitivity_classes.cc)
add_library(pliant::learning ALIAS pliant_learning)
set_target_properties(pliant_learning PROPERTIES EXPORT_NAME learning OUTPUT_NAME pliant_learning)
target_link_libraries(pliant_learning PUBLIC pliant_core PRIVATE NLopt::nlopt)
pliant_set_warnings(pliant_learning)
