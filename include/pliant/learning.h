// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `learning` layer: sensitivities learned from demonstrations (thesis
/// ch. 4, ISRR 2015, issue 12), OMPL-free.
#pragma once

// The probe-insertion task (§2.1).
#include <pliant/learning/probe_task.h>
// Demonstrations and their features (§2.2).
#include <pliant/learning/demonstration.h>
#include <pliant/learning/trajectory_features.h>
// Learning the weights (sensitivities) from them: PIIRL and its bootstrap (§2.3).
#include <pliant/learning/piirl.h>
#include <pliant/learning/piirl_bootstrap.h>
// Active learning (§2.3–2.4): samples around a demonstration, the task generator, the pair rule.
#include <pliant/learning/demonstration_sampler.h>
#include <pliant/learning/object_pair.h>
#include <pliant/learning/pair_selection.h>
#include <pliant/learning/task_generator.h>
// The loop (§2.4): demonstrations in, sensitivities out, and the active choice of the next task.
#include <pliant/learning/sensitivity_learner.h>
#include <pliant/learning/active_learning.h>
#include <pliant/learning/insertion_demonstrator.h>
// Judging what was learned: a path's deformation split by sensitivity class (thesis Table 4.1).
#include <pliant/learning/sensitivity_classes.h>
