// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Trilinear interpolation of the signed distance field (signed_distance_field.h).

#include <pliant/grid/signed_distance_field.h>

#include <algorithm>

namespace pliant::grid {

void SignedDistanceField::Interpolate(const Eigen::Vector3d& p_W, double* value, Eigen::Vector3d* gradient_W) const {
  const GridGeometry& g = geometry();
  const Eigen::Vector3d u = (g.X_GW() * p_W) / g.resolution() - Eigen::Vector3d::Constant(0.5);
  int i0[3];
  double t[3];
  bool active[3];  // false where the axis is clamped (or has a single cell)
  for (int a = 0; a < 3; ++a) {
    const int n = g.dims()[a];
    if (n == 1 || !(u[a] > 0.0)) {
      i0[a] = 0;
      t[a] = 0.0;
      active[a] = n > 1 && u[a] == 0.0;
    } else if (u[a] >= n - 1) {
      i0[a] = n - 2;
      t[a] = 1.0;
      active[a] = false;
    } else {
      i0[a] = std::min(static_cast<int>(u[a]), n - 2);
      t[a] = u[a] - i0[a];
      active[a] = true;
    }
  }
  const int step[3] = {g.dims().x() > 1 ? 1 : 0, g.dims().y() > 1 ? 1 : 0, g.dims().z() > 1 ? 1 : 0};
  double c[2][2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx)
        c[dx][dy][dz] = distances_[g.LinearIndex(
            GridIndex(i0[0] + dx * step[0], i0[1] + dy * step[1], i0[2] + dz * step[2]))];
  const double tx = t[0], ty = t[1], tz = t[2];
  auto lerp = [](double a, double b, double s) { return a + (b - a) * s; };
  const double c00 = lerp(c[0][0][0], c[1][0][0], tx), c10 = lerp(c[0][1][0], c[1][1][0], tx);
  const double c01 = lerp(c[0][0][1], c[1][0][1], tx), c11 = lerp(c[0][1][1], c[1][1][1], tx);
  const double c0 = lerp(c00, c10, ty), c1 = lerp(c01, c11, ty);
  *value = lerp(c0, c1, tz);
  if (gradient_W == nullptr) return;
  Eigen::Vector3d grad_G;
  const double dx0 = lerp(c[1][0][0] - c[0][0][0], c[1][1][0] - c[0][1][0], ty);
  const double dx1 = lerp(c[1][0][1] - c[0][0][1], c[1][1][1] - c[0][1][1], ty);
  grad_G.x() = active[0] ? lerp(dx0, dx1, tz) : 0.0;
  grad_G.y() = active[1] ? lerp(c10 - c00, c11 - c01, tz) : 0.0;
  grad_G.z() = active[2] ? c1 - c0 : 0.0;
  *gradient_W = g.X_WG().linear() * (grad_G / g.resolution());
}

}  // namespace pliant::grid
