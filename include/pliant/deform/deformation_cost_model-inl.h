// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_cost_model.h's templates; the rest is compiled
/// (src/deform/deformation_cost_model.cc, state_cost_kernel.cc). Do not include directly.
#pragma once

#include <cstdint>

#include <pliant/deform/internal/cell_transform.h>

namespace pliant::deform {

template <typename Visit>
void DeformationCostModel::VisitPointCells(const Eigen::Isometry3d& X_WB, Visit&& visit) const {
  const internal::CellTransform cells(environment_->geometry(), X_WB);
  for (int i = 0; i < body_->size(); ++i) {
    std::int32_t linear;
    const bool in = cells.Cell(body_->x()[i], body_->y()[i], body_->z()[i], &linear);
    visit(i, in, static_cast<std::int64_t>(linear));
  }
}

}  // namespace pliant::deform
