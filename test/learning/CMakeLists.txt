# Tests of the learning layer (one executable per file).
pliant_add_test(learning_trajectory_features_test trajectory_features_test.cc)  # demonstrations' features
