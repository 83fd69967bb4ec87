// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `sim` layer: the fast kinematic contact simulator (thesis App. B),
/// OMPL-free. So far: actuation noise models, the compliant PID controller and the surface-normal grid.
#pragma once

#include <pliant/sim/actuation_noise.h>
#include <pliant/sim/pid_controller.h>
#include <pliant/sim/surface_normal_grid.h>
