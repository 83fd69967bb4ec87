// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `sim` layer: the fast kinematic contact simulator (thesis App. B),
/// OMPL-free: actuation noise models, the compliant PID controller, the surface-normal grid,
/// the convex-region labels of free space, the contact simulator and particle simulation on threads.
#pragma once

#include <pliant/sim/actuation_noise.h>
#include <pliant/sim/contact_simulator.h>
#include <pliant/sim/convex_region_grid.h>
#include <pliant/sim/pid_controller.h>
#include <pliant/sim/simulate_particles.h>
#include <pliant/sim/surface_normal_grid.h>
