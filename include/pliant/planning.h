// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `planning` layer: OMPL-free planner cores.
#pragma once

#include <pliant/planning/deformation_astar.h>
