// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Triangle meshes from Collada, STL, OBJ, PLY and OFF files (read with assimp, which stays
/// out of this header), in metres, Z up, with node transforms applied.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <pliant/io/file_error.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::io {

/// The frame LoadTriangleMesh returns vertices in.
enum class MeshFrame {
  /// The file's root frame with Z up (default): Collada's `<up_axis>` is honoured, so a Z_UP
  /// file keeps its own coordinates exactly and a Y_UP file maps (x, y, z) ↦ (x, −z, y); the
  /// other formats have no up axis and are taken as written.
  kZUp,
  /// What assimp returns: its Y-up convention for Collada (a Z_UP file maps (x, y, z) ↦
  /// (x, z, −y)), as written for the others. OMPL.app reads its meshes this way, so the
  /// coordinates of OMPL.app `.cfg` files (start, goal, volume) are in this frame.
  kAsImported,
};

/// Options of LoadTriangleMesh and LoadMeshParts.
struct MeshLoadOptions {
  /// Extra factor applied after the file's own unit, finite and > 0 (e.g. 0.001 for an STL
  /// written in millimetres). Collada files carry `<unit meter=...>`, which assimp applies;
  /// STL, OBJ, PLY and OFF have no unit and are read as metres times `scale`.
  double scale = 1.0;
  /// Output frame.
  MeshFrame frame = MeshFrame::kZUp;
  /// Refuse files larger than this before parsing them (bytes).
  std::uint64_t max_file_bytes = std::uint64_t{1} << 30;
  /// Refuse scenes with more triangles than this (counted over node instances, before copying).
  std::int64_t max_triangles = 20'000'000;
  /// Refuse scenes with more vertices than this (counted like max_triangles).
  std::int64_t max_vertices = 60'000'000;
};

/// The triangles one scene node holds (all of its meshes), for assigning materials by name.
struct MeshPart {
  /// The node's name as the file gives it (Collada: the node's `name`, else its `id`; STL: the
  /// solid's name); names may repeat. An unnamed node is called "node<N>" (N: its depth-first
  /// position, root = 0).
  std::string name;
  /// Its triangles in the frame of MeshLoadOptions::frame, with the node's whole transform chain.
  model::TriangleMesh mesh;
};

/// A robot mesh as OMPL.app reads it (frame kAsImported).
struct OmplAppRobotMesh {
  model::TriangleMesh mesh;  ///< The triangles, as LoadTriangleMesh.
  /// OMPL.app's robot centre (RigidBodyGeometry::getRobotCenter): the mean of every vertex of
  /// every mesh instance, node transforms applied, after its assimp post-processing (GenNormals
  /// and JoinIdenticalVertices decide which vertices exist). OMPL.app subtracts it from the robot
  /// before placing it at a state (only x and y for SE(2) problems).
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
};

/// Loads an OMPL.app robot mesh and its centre in one import. @throws FileError as LoadMeshParts.
OmplAppRobotMesh LoadOmplAppRobotMesh(const std::string& path);

/// File extensions (lower case, with the dot) the loader accepts: .dae .stl .obj .ply .off.
/// Other formats assimp could read are refused: their unit and axis conventions are untested
/// here, and refusing them keeps assimp's less-fuzzed importers away from untrusted files.
std::vector<std::string> SupportedMeshExtensions();

/// Loads every triangle of a mesh file as one mesh (all parts concatenated in depth-first node
/// order). Import uses assimp's triangulation (polygons become triangles), drops points and
/// lines, and runs assimp's data-structure validation. Vertices with identical coordinates
/// within a part are merged, and triangles with a repeated corner after merging are dropped.
/// ASCII STL files must end with their `endsolid` line (assimp accepts truncated ones).
///
/// @throws FileError ("<path>: <problem>") for an unsupported extension, a missing, unreadable,
///         empty or oversized file, anything assimp refuses (corrupt, truncated, indices out of
///         range), a file another importer than its extension names had to read, a non-finite
///         vertex or transform, more than max_triangles/max_vertices, or no triangles at all.
/// @throws std::invalid_argument for a bad `scale`.
model::TriangleMesh LoadTriangleMesh(const std::string& path, const MeshLoadOptions& options = {});

/// LoadTriangleMesh split by scene node: one part per node that holds triangles, in
/// depth-first order. A mesh instanced by two nodes appears in both parts. Same errors.
std::vector<MeshPart> LoadMeshParts(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace pliant::io
