// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `deform` layer.
#pragma once

#include <pliant/deform/calibration.h>
#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/material_shape.h>
#include <pliant/deform/object_sensitivities.h>
#include <pliant/deform/object_surfaces.h>
#include <pliant/deform/out_of_bounds_policy.h>
#include <pliant/deform/pair_cost.h>
#include <pliant/deform/path_cost.h>
#include <pliant/deform/point_body.h>
#include <pliant/deform/voxel_topology.h>
