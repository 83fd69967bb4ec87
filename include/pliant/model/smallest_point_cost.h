// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The cost unit of a robot in its environment: the smallest positive price one body point can
/// pay, i.e. the smallest positive pair cost of Phillips-Grafflin 2017, Eq. 3.1 (§3.2.2), over
/// the environment's materials (its cells and the out-of-grid material) and the robot's point
/// materials. Every positive state cost is at least this, so costs divided by it are unit-free.
#pragma once

#include <pliant/model/cost_model.h>

namespace pliant::model {

/// Smallest positive Eq. 3.1 pair cost any point of any body of `model` can pay in its
/// environment, or 0 when no pair costs anything (every state then costs 0). Scans the
/// environment grid once (its distinct materials), so call it once per model, not per state.
double SmallestPointCost(const CostModel& model);

}  // namespace pliant::model
