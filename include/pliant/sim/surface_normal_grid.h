// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The surface-normal grid of the fast kinematic simulator: for every filled cell, the outward
/// normal(s) a penetrating point is pushed out along (Phillips-Grafflin 2017 App. B; research
/// notes §4.1).
///
/// Built in two passes, as the original simulator does:
///  1. every filled cell (SDF < 0 at its centre) gets the SDF gradient as its normal: central
///     differences of the cell values, normalised (one-sided at the grid border); a cell whose
///     difference is zero has no normal from this pass;
///  2. AddBox() overwrites, for an oriented box obstacle, every filled cell whose centre lies in
///     the box within 1.5 cells of its surface with the exact normals of the faces it is near:
///     one for a face cell, two for an edge cell, three for a corner cell, each paired with the
///     entry direction −normal (the motion that enters through that face). Unlike the original,
///     a face counts only where free space lies half a cell beyond it, so faces on the grid's
///     boundary or against other material (a box inside a filled region, the rim of a carved
///     hole) keep the SDF normal: a filled maze's floor and ceiling are not surfaces.
/// Mesh obstacles get their triangles' normals (AddTriangles).
/// Lookup(p, motion) returns, for the cell of p, the stored normal whose entry direction has the
/// largest dot product with the motion (a point entering an edge region from the side gets the
/// side's normal); a cell with only the SDF normal returns it whatever the motion. Box and mesh
/// normals keep their face planes, so a lookup also says how deep behind that face p lies: the
/// trilinear SDF rounds a box's edges, and the depth along a face normal it implies is not the
/// face's (decisions.md).
///
/// Storage is one int32 per cell (index into the filled cells' normals, −1 for free cells), so a
/// large mostly-free grid stays small. Immutable once built; safe to query from many threads.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/grid/signed_distance_field.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::sim {

/// A looked-up surface normal.
struct SurfaceNormal {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Outward unit normal, world frame.
  /// How far the point lies behind the normal's face plane (box and mesh normals; negative in
  /// front of it); nullopt for an SDF-gradient normal.
  std::optional<double> depth;
};

/// The normals of one filled cell.
struct CellNormals {
  /// Outward unit normals, world frame (the first `count`; the rest are zero).
  std::array<Eigen::Vector3f, 3> normals{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  /// Entry directions (−normal) of box normals.
  std::array<Eigen::Vector3f, 3> entries{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  /// Face planes of box and mesh normals: face i is {x : normals[i]·x = offsets[i]}, material
  /// behind it (normals[i]·x < offsets[i]).
  std::array<float, 3> offsets{0.0f, 0.0f, 0.0f};
  std::uint8_t count = 0;  ///< Normals stored (0–3).
  bool from_box = false;   ///< Set by AddBox or AddTriangles (entries are meaningful).
};

/// Normals of the filled cells of an SDF's grid (see the file comment).
class SurfaceNormalGrid final {
 public:
  /// Pass 1 over `sdf`. @throws std::invalid_argument for a null SDF.
  explicit SurfaceNormalGrid(std::shared_ptr<const grid::SignedDistanceField> sdf);

  /// Pass 2 for a box obstacle with pose X_WB and half extents (> 0, finite, metres).
  /// @throws std::invalid_argument for bad half extents or a non-finite pose.
  void AddBox(const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& half_extents);

  /// Pass 2 for a mesh obstacle (world frame, outward = counter-clockwise seen from outside):
  /// every filled cell whose centre lies within 1.5 cells of a triangle gets that triangle's
  /// normal (up to three distinct normals per cell, the nearest triangles first, each with
  /// entry direction −normal), replacing what the cell had. Degenerate triangles are skipped.
  /// A mesh's faces are surfaces by definition, so the box pass's "free space beyond" test does
  /// not apply: an inward-wound mesh gives inward normals.
  /// @throws std::invalid_argument for an invalid mesh (model::ValidateTriangleMesh).
  void AddTriangles(const model::TriangleMesh& mesh_W);

  /// The normal to push a point at p_W out along when it moves along `motion_W` (any length;
  /// zero: the first stored normal), with the point's depth behind that face when the normal
  /// comes from a box or a mesh (the contact simulator's exact depth). nullopt for a free cell,
  /// a point outside the grid, or a filled cell without a normal.
  std::optional<SurfaceNormal> Lookup(const Eigen::Vector3d& p_W, const Eigen::Vector3d& motion_W) const;

  /// The stored normals of a cell; nullptr for a free cell. @throws std::out_of_range outside.
  const CellNormals* Cell(const grid::GridIndex& index) const;

  const grid::SignedDistanceField& sdf() const { return *sdf_; }
  const grid::GridGeometry& geometry() const { return sdf_->geometry(); }

 private:
  std::shared_ptr<const grid::SignedDistanceField> sdf_;
  std::vector<std::int32_t> slot_;  // per cell: index into cells_, or −1 (free)
  std::vector<CellNormals> cells_;
};

}  // namespace pliant::sim
