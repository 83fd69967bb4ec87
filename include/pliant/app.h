// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `app` layer: scenario files in, ready-to-solve OMPL problems out.
#pragma once

#include <pliant/app/learned_problem.h>
#include <pliant/app/probe_learning.h>
#include <pliant/app/probe_problem.h>
#include <pliant/app/robot_problem.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/app/simulation_problem.h>
