// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Pictures of a deformable scene and a path for people (SVG) and 3-D viewers (PLY).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_cost_model.h>

namespace pliant::cli {

/// The convex hull of `points` (Andrew's monotone chain), counter-clockwise, duplicates removed;
/// fewer than 3 distinct points are returned as they are (sorted).
std::vector<Eigen::Vector2d> ConvexHull2d(std::vector<Eigen::Vector2d> points);

/// Three orthographic projections (top x–y, front x–z, side y–z) of the environment: each
/// pixel column is shaded by the fraction of material cells along the viewing ray, tinted
/// rigid (grey) or soft (orange, darker = more sensitive); the path is drawn as a polyline and
/// the body's swept outline as the convex hulls of its projected points at the path states.
void WriteSceneSvg(const deform::DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& path,
                   const std::string& title, std::ostream& out);

/// As WriteSceneSvg over `environment`, with the outlines given directly: one convex hull per
/// point set of `outlines_W` (world frame; e.g. one per link per drawn state of an arm) and the
/// polyline through `path_W` (e.g. an end-effector trace), start and end marked.
void WriteSceneSvgOutlines(const grid::VoxelGrid<deform::DeformationVoxel>& environment,
                           const std::vector<std::vector<Eigen::Vector3d>>& outlines_W,
                           const std::vector<Eigen::Vector3d>& path_W, const std::string& title, std::ostream& out);

/// As WriteSceneSvgOutlines with several polylines (e.g. one trajectory per simulated particle):
/// one trace is drawn bold, many thin and translucent, each with its end marked.
void WriteSceneSvgTraces(const grid::VoxelGrid<deform::DeformationVoxel>& environment,
                         const std::vector<std::vector<Eigen::Vector3d>>& outlines_W,
                         const std::vector<std::vector<Eigen::Vector3d>>& traces_W, const std::string& title,
                         std::ostream& out);

/// ASCII PLY: one vertex per material environment cell (coloured as in the SVG), the path
/// states (green) joined by edges, and the body's material points at a subset of path states.
void WriteScenePly(const deform::DeformationCostModel& model, const std::vector<Eigen::Isometry3d>& path,
                   std::ostream& out);

}  // namespace pliant::cli
