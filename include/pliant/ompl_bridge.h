// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `ompl_bridge` layer: the deformation cost model behind OMPL's seams.
#pragma once

#include <pliant/ompl_bridge/contact_state_propagator.h>
#include <pliant/ompl_bridge/deformation_astar_planner.h>
#include <pliant/ompl_bridge/deformation_motion_validator.h>
#include <pliant/ompl_bridge/deformation_objectives.h>
#include <pliant/ompl_bridge/deformation_validity_checker.h>
#include <pliant/ompl_bridge/gradient_trrt_planner.h>
#include <pliant/ompl_bridge/joint_space.h>
#include <pliant/ompl_bridge/learned_deformation_objective.h>
#include <pliant/ompl_bridge/motion_sampler.h>
#include <pliant/ompl_bridge/objective_kind.h>
#include <pliant/ompl_bridge/path_report.h>
#include <pliant/ompl_bridge/planner_registry.h>
#include <pliant/ompl_bridge/planning_query.h>
#include <pliant/ompl_bridge/probe_goal_region.h>
#include <pliant/ompl_bridge/probe_insertion_planner.h>
#include <pliant/ompl_bridge/probe_model.h>
#include <pliant/ompl_bridge/puncture_motion_validator.h>
#include <pliant/ompl_bridge/puncture_validity_checker.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_cost_model.h>
#include <pliant/ompl_bridge/state_map.h>
#include <pliant/ompl_bridge/surface_store.h>
#include <pliant/ompl_bridge/weighted_real_vector_state_space.h>
