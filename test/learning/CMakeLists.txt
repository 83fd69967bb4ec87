# Tests of the learning layer (one executable per file).
# The probe-insertion task (issue 12).
pliant_add_test(learning_probe_task_test probe_task_test.cc)
if(PLIANT_WITH_OMPL)  # needs pliant::io
  pliant_add_test(learning_probe_insertion_scenario_test probe_insertion_scenario_test.cc LIBS pliant::io)
endif()
pliant_add_test(learning_trajectory_features_test trajectory_features_test.cc)  # demonstrations' features
pliant_add_test(learning_piirl_test piirl_test.cc)  # PIIRL and its bootstrap (NLopt)
