// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `model` layer: configuration spaces, kinematic trees and the one cost-model seam.
#pragma once

#include <pliant/model/articulated_cost_model.h>
#include <pliant/model/articulated_point_body.h>
#include <pliant/model/cost_model.h>
#include <pliant/model/forward_kinematics.h>
#include <pliant/model/kinematic_tree.h>
#include <pliant/model/rigid_body_cost_model.h>
#include <pliant/model/rigid_body_pose_map.h>
#include <pliant/model/rigid_body_space.h>
#include <pliant/model/shape_mesh.h>
#include <pliant/model/smallest_point_cost.h>
#include <pliant/model/triangle_mesh.h>
#include <pliant/model/voxelize.h>
