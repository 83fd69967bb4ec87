// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// CellTransform's constructor (internal/cell_transform.h).

#include <pliant/deform/internal/cell_transform.h>

namespace pliant::deform::internal {

CellTransform::CellTransform(const grid::GridGeometry& g, const Eigen::Isometry3d& X_WB) {
  const Eigen::Isometry3d X_GB = g.X_GW() * X_WB;
  const double inv = 1.0 / g.resolution();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) a[3 * r + c] = static_cast<float>(X_GB.linear()(r, c) * inv);
    b[r] = static_cast<float>(X_GB.translation()[r] * inv);
    n[r] = static_cast<float>(g.dims()[r]);
    top[r] = static_cast<float>(g.dims()[r] - 1);
  }
  nx = g.dims().x();
  nxy = g.dims().x() * g.dims().y();
}

}  // namespace pliant::deform::internal
