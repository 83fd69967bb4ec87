// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The picture of a `pliant learn` run (Phillips-Grafflin 2017, ch. 4): a top view of the
/// scene's objects with the task targets and the demonstrations' tip paths, and a chart of the
/// recovered relative sensitivities with their replica intervals beside the truth.
#pragma once

#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::cli {

/// One object's bar of the chart: ratios to the reference object.
struct SensitivityBar {
  std::uint32_t id = 0;  ///< Object id.
  double value = 0.0;    ///< Estimated S_id / S_ref.
  double low = 0.0;      ///< 16 % replica quantile of it.
  double high = 0.0;     ///< 84 % replica quantile of it.
  double truth = 0.0;    ///< True S_id / S_ref.
};

/// What WriteLearningSvg draws.
struct LearningPicture {
  std::string title;                                    ///< First line of the picture.
  std::map<std::uint32_t, std::string> names;           ///< Object labels by id (else the id).
  std::vector<Eigen::Vector3d> targets;                 ///< Task targets.
  std::vector<std::string> target_labels;               ///< Their labels (e.g. the task number), as many.
  std::vector<std::vector<Eigen::Vector3d>> tip_paths;  ///< The probe tip along each demonstration (world).
  std::uint32_t reference = 0;                          ///< The object the ratios are relative to.
  std::vector<SensitivityBar> bars;                     ///< One per object (empty: no estimate).
};

/// SVG: on the left the x–y top view of `environment`'s objects (the convex hull of each
/// object's cell columns, labelled), the targets and the tip paths; on the right the ratios on a
/// log axis, the estimate as a dot with its 16–84 % interval and the truth as a bar.
void WriteLearningSvg(const grid::VoxelGrid<deform::DeformationVoxel>& environment, const LearningPicture& picture,
                      std::ostream& out);

}  // namespace pliant::cli
