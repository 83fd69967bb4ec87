// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `app` layer: scenario files in, ready-to-solve OMPL problems out.
#pragma once

#include <pliant/app/robot_problem.h>
#include <pliant/app/scenario_problem.h>
#include <pliant/app/simulation_problem.h>
