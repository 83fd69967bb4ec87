// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `collision` layer: exact rigid checks with FCL (link pliant::collision).
#pragma once

#include <pliant/collision/articulated_collision_checker.h>
#include <pliant/collision/hybrid_cost_model.h>
#include <pliant/collision/mesh_collision_checker.h>
