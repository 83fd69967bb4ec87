// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `learning` layer (thesis ch. 4, issue 12): learning sensitivities from
/// demonstrations — demonstrations and their per-time-step features.
#pragma once

// Demonstrations and their features.
#include <pliant/learning/demonstration.h>
#include <pliant/learning/trajectory_features.h>
