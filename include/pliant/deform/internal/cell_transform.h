// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The body-point → grid-cell arithmetic of one pose, written once for scalars and for
/// GCC/Clang vector lanes, so that every per-point loop (EvaluateState's scalar, 4-lane and
/// AVX2 kernels, ComputeContacts, VisitPointCells) agrees on which cell a point is in. Not API.
/// @cond internal
#pragma once

#include <cstdint>

#include <Eigen/Geometry>

#include <pliant/core/internal/always_inline.h>
#include <pliant/grid/grid_geometry.h>

// GCC and Clang: 4-lane vectors (SSE2 on x86-64, NEON on AArch64). Other compilers get the
// scalar loop only; test/deform/state_cost_kernel_fallback_check.cc compiles that configuration
// by predefining PLIANT_DEFORM_VECTOR_KERNEL=0 (what differs is only left out, so no inline
// definition changes with it).
#if !defined(PLIANT_DEFORM_VECTOR_KERNEL)
#if defined(__GNUC__)
#define PLIANT_DEFORM_VECTOR_KERNEL 1
#else
#define PLIANT_DEFORM_VECTOR_KERNEL 0
#endif
#endif

namespace pliant::deform::internal {

#if PLIANT_DEFORM_VECTOR_KERNEL
/// Four floats, one body point per lane, for EvaluateState's SIMD loop.
typedef float Float4 __attribute__((vector_size(16)));
/// Four int32 lanes (cell indices, lane masks).
typedef std::int32_t Int4 __attribute__((vector_size(16)));

/// Truncating float → int32 (static_cast semantics) per lane; by pointer so no function
/// returns an AVX vector by value.
template <typename I, typename F>
PLIANT_ALWAYS_INLINE void ConvertToInt(const F& v, I* out) {
  *out = __builtin_convertvector(v, I);
}
#endif

/// Truncating float → int32 (static_cast semantics).
PLIANT_ALWAYS_INLINE void ConvertToInt(const float& v, std::int32_t* out) { *out = static_cast<std::int32_t>(v); }

/// Body-to-cell-coordinates map of one pose, in floats: u = A·p_B + b is the point in grid
/// cell units (cell (i,j,k) covers [i, i+1) …).
struct CellTransform {
  float a[9];
  float b[3];
  float n[3];   // dims as floats
  float top[3]; // largest valid cell coordinate, dims − 1
  std::int32_t nx, nxy;

  /// The map of pose X_WB in grid g (compiled: src/deform/cell_transform.cc).
  CellTransform(const grid::GridGeometry& g, const Eigen::Isometry3d& X_WB);

  /// The arithmetic of Cell, written once for F = float (I = int32; *inside is 1 or 0) and for
  /// GCC/Clang vectors (I the int vector; *inside is −1 in the lanes inside, else 0), so the
  /// scalar and SIMD loops compute bit-identical cells. Clamped with std::min's rule
  /// (NaN-safe) before the float→int conversion, so `linear` is always a valid index.
  template <typename F, typename I>
  PLIANT_ALWAYS_INLINE void CellOf(const F& x, const F& y, const F& z, I* linear, I* inside) const {
    const F ux = a[0] * x + a[1] * y + a[2] * z + b[0];
    const F uy = a[3] * x + a[4] * y + a[5] * z + b[1];
    const F uz = a[6] * x + a[7] * y + a[8] * z + b[2];
    *inside = (ux >= 0.0f) & (ux < n[0]) & (uy >= 0.0f) & (uy < n[1]) & (uz >= 0.0f) & (uz < n[2]);
    const F px = ux > 0.0f ? ux : F{}, py = uy > 0.0f ? uy : F{}, pz = uz > 0.0f ? uz : F{};
    const F tx = F{} + top[0], ty = F{} + top[1], tz = F{} + top[2];
    const F cx = tx < px ? tx : px, cy = ty < py ? ty : py, cz = tz < pz ? tz : pz;
    I ix, iy, iz;
    ConvertToInt(cx, &ix);
    ConvertToInt(cy, &iy);
    ConvertToInt(cz, &iz);
    *linear = ix + nx * iy + nxy * iz;
  }

  /// Cell of body point (x, y, z); returns false if outside.
  bool Cell(float x, float y, float z, std::int32_t* linear) const {
    std::int32_t inside;
    CellOf(x, y, z, linear, &inside);
    return inside != 0;
  }
};

}  // namespace pliant::deform::internal

/// @endcond
