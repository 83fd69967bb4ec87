// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `sim` layer: the fast kinematic contact simulator (thesis App. B),
/// OMPL-free. So far: actuation noise models and the compliant PID controller.
#pragma once

#include <pliant/sim/actuation_noise.h>
#include <pliant/sim/pid_controller.h>
