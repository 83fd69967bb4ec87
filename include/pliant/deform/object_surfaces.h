// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Per-object surfaces of an environment carved by a rigid probe, and the puncture test on them
/// (Phillips-Grafflin 2017, WPI PhD thesis, ch. 4 / ISRR 2015; research notes §2.5): pushing into
/// a soft object is allowed, cutting through it is not.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/deformation_voxel.h>
#include <pliant/deform/point_body.h>
#include <pliant/deform/voxel_topology.h>
#include <pliant/grid/voxel_grid.h>

namespace pliant::deform {

/// One object's topology before and after carving.
struct ObjectPuncture {
  /// DeformationVoxel::object_id of the object.
  std::uint32_t object_id = 0;
  /// Topology of the object as it is in the environment.
  VoxelTopology intact;
  /// Topology of the object without its carved voxels.
  VoxelTopology carved;
  /// Voxels carved out of it so far.
  int removed_voxels = 0;
  /// True if carving changed the topology: a new tunnel, a split or vanished piece, or an opened
  /// or new cavity.
  bool punctured() const { return carved != intact; }
};

/// The carved state of the objects of one environment, as a planner carries it from state to state.
///
/// Trackable objects: every object id > 0 that has at least one soft (D > 0) material voxel.
/// Rigid voxels cannot be carved (a probe in them is a collision, refused by the cost model), and
/// id 0 is "no object". An object's voxels are all material cells with its id, rigid ones included.
/// Outside the grid is never part of an object, so object cells on the grid border are surface.
///
/// Carve() marks the soft cells of an object that probe points lie in as removed and their
/// not-removed 6-neighbours of the same object as exposed surface (the thesis' −1 / +1 flags);
/// the environment grid is not modified. Puncture is a change of an object's topology (pieces,
/// holes, voids) with respect to the intact object, evaluated with ComputeVoxelTopology
/// (6-connected object) on the object's bounding box, only for objects that were carved. When the
/// cells carved since the last known topology can be removed one by one as simple points
/// (IsSimpleVoxel) — a probe advancing into tissue — the topology is known without that pass.
///
/// Copies are cheap: the environment and the per-object intact data are shared (immutable); a copy
/// holds only the carved cells of carved objects (sorted vectors). Copies carve independently.
/// Const member functions are safe to call concurrently.
class ObjectSurfaces final {
 public:
  /// Extracts the objects and their surfaces and computes their intact topology (linear in the
  /// bounding-box volume of the soft objects).
  /// @param incremental use the simple-point fast path (false: always the full Euler pass; for tests).
  /// @throws std::invalid_argument if `environment` is null.
  explicit ObjectSurfaces(std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> environment,
                          bool incremental = true);

  /// Carves the object voxels that the world points lie in. Points outside the grid, in empty
  /// space, in rigid voxels or in voxels of id 0 carve nothing.
  /// @throws std::invalid_argument naming the first non-finite point (nothing is carved then).
  void Carve(const std::vector<Eigen::Vector3d>& points_W);
  /// Carves with the points of a rigid probe at pose X_WB.
  /// @throws std::invalid_argument for a non-finite pose.
  void Carve(const PointBody& probe, const Eigen::Isometry3d& X_WB);

  /// Computes and caches the carved topology of the objects carved since the last call. Call it
  /// after the last Carve of a motion so copies of this state start with a filled cache.
  void UpdateTopology();
  /// True if any carved object's topology differs from its intact one (§2.5 step 6, corrected).
  /// Uses the cache where it is fresh and computes the rest without storing it.
  bool Punctured() const;
  /// Topology of every carved object, sorted by id (objects never carved are intact and omitted).
  std::vector<ObjectPuncture> CarvedObjects() const;
  /// Topology of one object, carved or not. @throws std::invalid_argument for an id that is not
  /// a trackable object.
  ObjectPuncture Object(std::uint32_t object_id) const;

  /// Ids of the trackable objects, ascending.
  std::vector<std::uint32_t> object_ids() const;
  /// Current surface voxels of an object (its voxels with a 6-neighbour outside it, where carved
  /// voxels are outside), as ascending linear indices of the environment grid.
  /// @throws std::invalid_argument for an id that is not a trackable object.
  std::vector<std::int64_t> SurfaceVoxels(std::uint32_t object_id) const;
  /// Carved voxels of an object, ascending linear indices. @throws as SurfaceVoxels.
  std::vector<std::int64_t> RemovedVoxels(std::uint32_t object_id) const;
  /// The environment.
  const grid::VoxelGrid<DeformationVoxel>& environment() const;

 private:
  // Immutable per-environment data, shared by all copies.
  class Shared;
  // Carved state of one object in this copy.
  struct Carving {
    int object = 0;                         // index into Shared's objects
    std::vector<std::int64_t> removed;      // sorted environment linear indices
    std::vector<std::int64_t> exposed;      // sorted: not-removed object voxels next to a removed one
    std::optional<VoxelTopology> topology;  // of the current `removed`; reset by Carve
    VoxelTopology base;                     // of `removed` without `pending`
    std::vector<std::int64_t> pending;      // sorted: removed since `base` was known
  };

  const Carving* FindCarving(int object) const;
  VoxelTopology CarvedTopology(const Carving& carving) const;
  bool PendingAreSimple(const Carving& carving) const;
  ObjectPuncture Report(int object, const Carving* carving) const;
  int ObjectIndex(std::uint32_t object_id) const;

  // Above this many pending cells the greedy pass (quadratic at worst) gives way to the full one.
  static constexpr std::size_t kMaxIncrementalCells = 4096;

  std::shared_ptr<const Shared> shared_;
  bool incremental_ = true;
  std::vector<Carving> carvings_;  // sorted by object; only carved objects
};

}  // namespace pliant::deform
