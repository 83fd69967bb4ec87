// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The demonstration-task generator of the active-learning loop (Phillips-Grafflin 2017, §4.4;
/// research notes §2.4, the original's ComputeTrialSetup as read there): for an object pair
/// (i, j), a target between the two objects for the expert to insert the probe to.
///
/// 1. One distance field per object (exact EDT of its cells, metres between cell centres).
/// 2. "Minimum Voronoi points": free cells (no material) where |d_i − d_j| ≤ one cell — the
///    bisector of the two objects — keeping those whose min(d_i, d_j) is the smallest (ties
///    within `tie_tolerance`): where the two objects come closest. Our addition: that smallest
///    distance must be ≤ `max_edge_distance`, so only objects facing each other across a gap
///    have edge points. None: kNoEdgePoints.
/// 3. One of them, uniformly at random, is the **edge point** (its cell centre).
/// 4. The **watershed map** of the environment's SDF: from each cell, steepest ascent over the
///    26 neighbours (to the neighbour of largest rise per unit length, strictly rising) ends at a
///    local maximum, or is "infinite" when it reaches a border cell from which the field still
///    rises outward (the ascent would leave the grid). Finite cells lie inside the object
///    cluster: in gaps and hollows, not in the open space around it.
/// 5. Up to `max_target_checks` candidates uniform in the shell d_min ≤ ‖x − edge‖ ≤ d_max; the
///    first that is in the grid, whose cell has SDF ≥ `min_clearance` and a finite watershed
///    value, is the **target**. Our addition (`nearest_pair_only`): no third object may be
///    nearer to the target's cell than the farther of the two, so a target near the end of a gap
///    does not land in the next gap, between other objects. None: kNoTargetPoints.
///
/// The per-environment part (fields, SDF, watershed) is built once by the constructor; a
/// TaskGenerator is immutable and safe to share between threads (Generate takes the caller's Rng).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/core/random.h>
#include <pliant/deform/deformation_voxel.h>
#include <pliant/grid/signed_distance_field.h>
#include <pliant/grid/voxel_grid.h>
#include <pliant/learning/object_pair.h>
#include <pliant/learning/probe_task.h>

namespace pliant::learning {

/// Options of TaskGenerator, in metres. The original took d_min, d_max and the clearance per
/// request from a client that is not public; the defaults are ours, for the shipped six-object
/// scene (6 cm cubes, 1 cm gaps, 2.5 mm cells, a 2.5 mm-radius probe: docs/decisions.md).
struct TaskGeneratorParams {
  /// d_min: smallest distance of the target from the edge point (finite, ≥ 0). Default 5 mm:
  /// half a gap, so the target is not the edge point itself.
  double min_target_distance = 0.005;
  /// d_max: largest distance (finite, ≥ d_min, > 0). Default 2 cm: a third of an object's side,
  /// so the target stays between the same two objects.
  double max_target_distance = 0.02;
  /// Smallest SDF value (distance to the nearest material cell centre) at the target's cell
  /// (finite, ≥ 0). Default 3.75 mm: the middle two cells of the shipped scene's 1 cm gaps at
  /// 2.5 mm cells (chosen as a 2.5 mm probe's radius plus half a cell; the original's rule was
  /// "a probe diameter from an obstacle"; docs/decisions.md).
  double min_clearance = 0.00375;
  /// An edge point is at most this far from both objects (> 0, +inf allowed = the original's
  /// behaviour). Default 1 cm: gaps up to 2 cm wide.
  double max_edge_distance = 0.01;
  /// Ties of min(d_i, d_j) when keeping the smallest (finite, ≥ 0). Default 1e-5 m, the
  /// original's 1e-3 in its centimetre units.
  double tie_tolerance = 1e-5;
  /// Refuse targets nearer to a third object than to the farther of the pair (step 5).
  bool nearest_pair_only = true;
  /// Candidate targets drawn before kNoTargetPoints, ≥ 1.
  int max_target_checks = 1000;
  /// Threads for the distance transforms (≤ 1: serial).
  int num_threads = 1;

  /// @throws std::invalid_argument naming the field and its value.
  void Validate() const;
};

/// Outcome of TaskGenerator::Generate.
enum class TaskGenerationStatus {
  kOk,              ///< A task.
  kNoEdgePoints,    ///< The two objects do not face each other across a gap (step 2).
  kNoTargetPoints,  ///< No candidate passed within max_target_checks (step 5).
  kUnknownObject,   ///< An id of the pair has no cell in the environment.
};

/// "ok", "no-edge-points", "no-target-points" or "unknown-object".
const char* ToString(TaskGenerationStatus status);

/// A demonstration task: insert the probe's tip to `target`, between the pair's objects.
struct DemonstrationTask {
  ObjectPair pair;                                       ///< The two objects.
  Eigen::Vector3d edge_point = Eigen::Vector3d::Zero();  ///< Where they come closest (world).
  Eigen::Vector3d target = Eigen::Vector3d::Zero();      ///< The probe tip's target (world).
};

/// Result of TaskGenerator::Generate; `task` is meaningful for kOk (edge_point also for
/// kNoTargetPoints).
struct TaskGenerationResult {
  TaskGenerationStatus status = TaskGenerationStatus::kOk;  ///< Outcome.
  DemonstrationTask task;                                   ///< The task (see above).
  int num_edge_points = 0;                                  ///< Minimum Voronoi points found.
  int target_checks = 0;                                    ///< Candidate targets drawn.
};

/// The closest-approach task generator of the file comment over one environment.
class TaskGenerator final {
 public:
  /// Builds the per-object distance fields (every object id > 0 with a material cell), the SDF
  /// and the watershed map: (2 + objects) floats and one int per cell.
  /// @throws std::invalid_argument for a null environment or invalid params.
  explicit TaskGenerator(std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>> environment,
                         TaskGeneratorParams params = {});

  /// Steps 2–5 for `pair`, drawing from `rng` (one UniformInt for the edge point, three uniform
  /// draws per candidate).
  TaskGenerationResult Generate(const ObjectPair& pair, core::Rng& rng) const;

  /// Step 2: the minimum Voronoi points of `pair` (cell centres, ascending linear index); empty
  /// if an object is unknown or the pair has none.
  std::vector<Eigen::Vector3d> EdgePoints(const ObjectPair& pair) const;
  /// The pairs of objects with at least one edge point, ascending: the pairs Generate can serve
  /// (a target can still fail to exist for a tight clearance).
  std::vector<ObjectPair> PairsWithEdgePoints() const;

  /// Step 4 at a cell: the cell centre of the local maximum its ascent reaches, or nullopt if
  /// the ascent leaves the grid. @throws std::out_of_range outside the grid.
  std::optional<Eigen::Vector3d> WatershedMaximum(const grid::GridIndex& cell) const;
  /// Step 5's test for `pair`: `p_W` is in the grid, its cell's SDF ≥ min_clearance (less 1e-6
  /// of a cell for the float rounding of the stored field), its watershed value is finite, and
  /// (nearest_pair_only) no third object is nearer than the farther of the pair. False if an
  /// object of the pair is unknown.
  bool IsTargetCandidate(const ObjectPair& pair, const Eigen::Vector3d& p_W) const;

  /// Ids of the objects, ascending.
  std::vector<std::uint32_t> object_ids() const;
  /// True if the environment has a cell of object `id`.
  bool HasObject(std::uint32_t id) const { return object_distances_.count(id) == 1; }
  /// The environment's SDF (material cells occupied).
  const grid::SignedDistanceField& sdf() const { return sdf_; }
  /// The environment.
  const grid::VoxelGrid<deform::DeformationVoxel>& environment() const { return *environment_; }
  /// The params.
  const TaskGeneratorParams& params() const { return params_; }

 private:
  std::vector<std::int64_t> EdgeCells(std::uint32_t i, std::uint32_t j) const;

  std::shared_ptr<const grid::VoxelGrid<deform::DeformationVoxel>> environment_;
  TaskGeneratorParams params_;
  std::map<std::uint32_t, std::vector<float>> object_distances_;  // metres, per cell, per object id
  grid::SignedDistanceField sdf_;
  std::vector<std::int32_t> watershed_;  // linear index of the local maximum, −1 = infinite
};

/// `params` with `target` set to the task's target, validated: the ProbeTaskParams of a
/// generated task (the caller chooses tolerance, planes and the rest).
/// @throws std::invalid_argument as ProbeTaskParams::Validate.
ProbeTaskParams WithTarget(const ProbeTaskParams& params, const Eigen::Vector3d& target);

}  // namespace pliant::learning
