// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `grid` layer.
#pragma once

#include <pliant/grid/connected_components.h>
#include <pliant/grid/distance_transform.h>
#include <pliant/grid/grid_geometry.h>
#include <pliant/grid/signed_distance_field.h>
#include <pliant/grid/voxel_grid.h>
