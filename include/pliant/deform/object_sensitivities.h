// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// An environment with per-object sensitivities put in: what planning with learned
/// sensitivities (Phillips-Grafflin 2017, ch. 4; research notes §2.2) plans against.
///
/// Chapter 4 learns one sensitivity S_k per environment object from demonstrations; the cost of
/// Eq. 3.1 is then evaluated on the grid whose material voxels of object k carry S_k.
#pragma once

#include <cstdint>
#include <map>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::deform {

/// A copy of `environment` in which every material voxel (DeformationVoxel::is_material) of an
/// object in `sensitivities` (object id → S) has sensitivity S. Deformability and object id are
/// kept (a rigid voxel stays rigid); voxels of other objects, and empty space, are unchanged.
/// S = 0 on a voxel of D 1 turns it into empty space (the two are indistinguishable), so that
/// object cannot be given a sensitivity again.
/// @throws std::invalid_argument for an S that is NaN, negative, or finite but beyond the float
///         range (stored S is a float), or for ids that no material voxel has (all named).
grid::VoxelGrid<DeformationVoxel> WithObjectSensitivities(const grid::VoxelGrid<DeformationVoxel>& environment,
                                                          const std::map<std::uint32_t, double>& sensitivities);

/// The sensitivity of every material object (id > 0) of `environment`: the inverse of
/// WithObjectSensitivities (e.g. the hidden truth of a learning study).
/// @throws std::invalid_argument if one object's voxels disagree on S (naming the object).
std::map<std::uint32_t, double> ObjectSensitivities(const grid::VoxelGrid<DeformationVoxel>& environment);

}  // namespace pliant::deform
