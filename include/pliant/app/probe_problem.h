// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A scenario with `[pliant.probe]` (the probe-insertion task of Phillips-Grafflin 2017, ch. 4;
/// research/algorithms.md §2.1, §2.5) planned through the probe seams of ompl_bridge.
#pragma once

#include <pliant/app/scenario_problem.h>
#include <pliant/learning/probe_task.h>

namespace pliant::app {

/// Turns the rigid-body problem of a probe scenario into the probe-insertion problem: the
/// PunctureValidityChecker and PunctureMotionValidator over the problem's checked model (the
/// deformation model carves), and a ProbeGoalRegion goal instead of the scenario's goal pose
/// (which then only documents one pose of the region). Sets problem->probe.
/// @param check_start reject a start the probe checker finds invalid (a task constraint or a
///        puncture; the cost model's feasibility was checked when the problem was built).
/// @throws ArgumentError naming `source` for a state space other than se3, a start that
///         violates the task, or a goal region that cannot be sampled.
void InstallProbeTask(const learning::ProbeTaskParams& params, const std::string& source, bool check_start,
                      DeformationProblem* problem);

}  // namespace pliant::app
