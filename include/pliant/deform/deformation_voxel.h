// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The per-voxel material of a deformable scene or body: deformability D, sensitivity S, object.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis), §3.2.1: each voxel carries a deformability in
/// [0, 1] (0 = rigid) and a sensitivity >= 0 (the price of deforming it).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include <pliant/core/error.h>

namespace pliant::deform {

/// Material of one voxel or body point. Empty space is {D 1, S 0, id 0}; rigid is D 0.
/// Stored as floats (12 bytes) so the cost kernel gathers one cache line per lookup.
struct DeformationVoxel {
  /// How much of a deformation this voxel takes, in [0, 1]; 0 = rigid.
  float deformability = 1.0f;
  /// Cost weight of deforming it, >= 0, finite or +inf ("never deform").
  float sensitivity = 0.0f;
  /// Object this voxel belongs to; 0 = none (empty space).
  std::uint32_t object_id = 0;

  /// Empty space: D 1, S 0, id 0.
  static constexpr DeformationVoxel Empty() { return {1.0f, 0.0f, 0u}; }
  /// A rigid voxel (D 0) with the given sensitivity and object.
  static constexpr DeformationVoxel Rigid(float sensitivity = 1.0f, std::uint32_t object_id = 0) {
    return {0.0f, sensitivity, object_id};
  }
  /// True for D 0.
  bool is_rigid() const { return deformability == 0.0f; }
  /// True for anything but empty space (D 1, S 0): the cells Eq. 3.1 can charge or refuse.
  /// Used for the SDF (so the broad phase never skips a cell that costs), contacts and
  /// connected components.
  bool is_material() const { return !(deformability == 1.0f && sensitivity == 0.0f); }

  friend bool operator==(const DeformationVoxel& a, const DeformationVoxel& b) {
    return a.deformability == b.deformability && a.sensitivity == b.sensitivity && a.object_id == b.object_id;
  }
  friend bool operator!=(const DeformationVoxel& a, const DeformationVoxel& b) { return !(a == b); }
};

/// Checks the documented ranges: D finite in [0, 1]; S >= 0 and not NaN (+inf allowed).
/// @param context names the caller's input in the message (file, key, box name ...).
/// @throws std::invalid_argument naming the field and value.
inline void ValidateDeformationVoxel(const DeformationVoxel& v, const std::string& context) {
  PLIANT_THROW_UNLESS(std::isfinite(v.deformability) && v.deformability >= 0.0f && v.deformability <= 1.0f,
                      context << ": deformability must be in [0, 1], got " << v.deformability);
  PLIANT_THROW_UNLESS(!std::isnan(v.sensitivity) && v.sensitivity >= 0.0f,
                      context << ": sensitivity must be >= 0 (or inf), got " << v.sensitivity);
}

}  // namespace pliant::deform
