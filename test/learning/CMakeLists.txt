# Tests of the learning layer (one executable per file unless PLIANT_UNITY_TESTS).
# The probe-insertion task (issue 12).
pliant_add_test(learning_probe_task_test probe_task_test.cc)
if(PLIANT_WITH_OMPL)  # needs pliant::io
  pliant_add_test(learning_probe_insertion_scenario_test probe_insertion_scenario_test.cc LIBS pliant::io)
endif()
pliant_add_test(learning_trajectory_features_test trajectory_features_test.cc)  # demonstrations' features
pliant_add_test(learning_piirl_test piirl_test.cc)  # PIIRL and its bootstrap (NLopt)
# Active learning (§2.3–2.4): samples around demonstrations, the task generator, the pair rule.
pliant_add_test(learning_demonstration_sampler_test demonstration_sampler_test.cc)
pliant_add_test(learning_task_generator_test task_generator_test.cc)
if(PLIANT_WITH_OMPL)  # needs pliant::io
  pliant_add_test(learning_task_generator_scenario_test task_generator_scenario_test.cc LIBS pliant::io)
endif()
pliant_add_test(learning_pair_selection_test pair_selection_test.cc)
pliant_add_test(learning_active_learning_test active_learning_test.cc)  # the learner and the active loop
pliant_add_test(learning_insertion_demonstrator_test insertion_demonstrator_test.cc)  # the synthetic expert
pliant_add_test(learning_sensitivity_classes_test sensitivity_classes_test.cc)  # per-class costs (Table 4.1)
