// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The pair cost of Eq. 3.1: the price of an environment voxel and a body point sharing a cell.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis), Eq. 3.1; ICRA 2014 "Toward Efficient Deformable
/// Planning". For environment voxel e and body point r:
///   - D_e = D_r = 0 (rigid against rigid): infeasible — tested first;
///   - else S_e = 0 or S_r = 0: cost 0;
///   - else cost = D_e/(D_e+D_r)·S_e + D_r/(D_e+D_r)·S_r (the softer side takes the larger share).
/// A term whose weight D/(D_e+D_r) is 0 contributes 0 even when its S is +inf (a rigid voxel
/// never deforms, whatever its sensitivity). An infinite total is infeasible too.
#pragma once

#include <limits>
#include <optional>

#include <pliant/deform/deformation_voxel.h>

namespace pliant::deform {
namespace internal {

/// Branch-free form of Eq. 3.1 used by every kernel, so there is one definition of the rule.
/// Writes the cost (0 when infeasible) and returns 1 if the pair is infeasible.
inline int PairCostKernel(float de, float se, float dr, float sr, float* cost) {
  const bool rigid = (de == 0.0f) & (dr == 0.0f);
  const float inv = rigid ? 0.0f : 1.0f / (de + dr);
  const float te = de > 0.0f ? de * inv * se : 0.0f;
  const float tr = dr > 0.0f ? dr * inv * sr : 0.0f;
  const float c = ((se == 0.0f) | (sr == 0.0f)) ? 0.0f : te + tr;
  const bool infeasible = rigid | (c == std::numeric_limits<float>::infinity());
  *cost = infeasible ? 0.0f : c;
  return infeasible ? 1 : 0;
}

}  // namespace internal

/// Eq. 3.1 for one pair. @returns the cost, or nullopt if the pair is infeasible.
/// @pre both voxels pass ValidateDeformationVoxel (checked only in debug builds).
inline std::optional<double> PairCost(const DeformationVoxel& environment, const DeformationVoxel& body) {
  PLIANT_ASSERT(environment.deformability >= 0.0f && body.deformability >= 0.0f);
  float cost;
  if (internal::PairCostKernel(environment.deformability, environment.sensitivity, body.deformability,
                               body.sensitivity, &cost))
    return std::nullopt;
  return static_cast<double>(cost);
}

}  // namespace pliant::deform
