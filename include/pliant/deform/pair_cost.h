// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The pair cost of Eq. 3.1: the price of an environment voxel and a body point sharing a cell.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis), Eq. 3.1; ICRA 2014 "Toward Efficient Deformable
/// Planning". For environment voxel e and body point r:
///   - D_e = D_r = 0 (rigid against rigid): infeasible — tested first;
///   - else e or r is empty space (D = 1, S = 0): cost 0;
///   - else cost = D_e/(D_e+D_r)·S_e + D_r/(D_e+D_r)·S_r (the softer side takes the larger share),
///     as the thesis writes it: only the side being deformed contributes, so a rigid robot with
///     S_r = 0 pushing into tissue pays S_e, and a soft robot against a rigid S_e = 0 wall pays
///     its own S_r. (The original code's "zero if either S is 0" made both free; its robot
///     grids marked empty corner voxels with S = 0. docs/decisions.md.)
/// A term whose weight D/(D_e+D_r) is 0 contributes 0 even when its S is +inf (a rigid voxel
/// never deforms, whatever its sensitivity). An infinite total is infeasible too.
#pragma once

#include <limits>
#include <optional>

#include <pliant/core/internal/always_inline.h>
#include <pliant/deform/deformation_voxel.h>

namespace pliant::deform {
namespace internal {

/// Branch-free form of Eq. 3.1 used by every kernel, so there is one definition of the rule.
/// Writes the cost (0 when infeasible) and the infeasibility. F is float — then *infeasible
/// is 1 or 0 — or a GCC/Clang float vector with one pair per lane (the SIMD state cost):
/// comparisons are lane masks, `?:` selects per lane (both arms are evaluated, the discarded
/// lane may hold inf/NaN), and *infeasible is −1 in the infeasible lanes, else 0. Vectors
/// pass by reference and results by pointer, so no function passes an AVX vector by value.
template <typename F, typename M>
PLIANT_ALWAYS_INLINE void PairCostKernel(const F& de, const F& se, const F& dr, const F& sr, F* cost, M* infeasible) {
  const auto rigid = (de == 0.0f) & (dr == 0.0f);
  // Divide rather than multiply by 1/(de + dr): x / x is exactly 1, so a rigid side gives
  // exactly the other side's S, and a subnormal sum cannot overflow a reciprocal to inf.
  const F sum = rigid ? F{} + 1.0f : de + dr;
  const F te = de > 0.0f ? de / sum * se : F{};
  const F tr = dr > 0.0f ? dr / sum * sr : F{};
  const F c = (((de == 1.0f) & (se == 0.0f)) | ((dr == 1.0f) & (sr == 0.0f))) ? F{} : te + tr;
  const auto bad = rigid | (c == std::numeric_limits<float>::infinity());
  *cost = bad ? F{} : c;
  *infeasible = bad;
}

}  // namespace internal


/// Eq. 3.1 for one pair. @returns the cost, or nullopt if the pair is infeasible.
/// @pre both voxels pass ValidateDeformationVoxel (checked only in debug builds).
inline std::optional<double> PairCost(const DeformationVoxel& environment, const DeformationVoxel& body) {
  PLIANT_ASSERT(environment.deformability >= 0.0f && body.deformability >= 0.0f);
  float cost;
  int infeasible;
  internal::PairCostKernel(environment.deformability, environment.sensitivity, body.deformability, body.sensitivity,
                           &cost, &infeasible);
  if (infeasible) return std::nullopt;
  return static_cast<double>(cost);
}

}  // namespace pliant::deform
