// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Exact rigid collision checks of an articulated robot: its links' rigid meshes against each
/// other (self-collision) and against a rigid environment mesh, with FCL 0.7 (OBBRSS
/// hierarchies, exact triangle–triangle tests; J. Pan, S. Chitta, D. Manocha, "FCL: A General
/// Purpose Library for Collision and Proximity Queries", ICRA 2012). FCL stays out of this header.
///
/// Which link pairs are checked (self-collision):
/// - only links with triangles take part (a link without geometry needs no pair);
/// - links welded together by fixed joints form one rigid body (their relative pose is
///   constant), and pairs inside one body are never checked (e.g. the Panda's link7, link8
///   and hand);
/// - two bodies joined by a moving joint are adjacent and never checked; so are a body and
///   a descendant body when every body on the chain between them has no geometry (a
///   geometry-less link between two joints, as in a two-axis wrist, does not separate the
///   links it joins). Siblings are checked (the Panda's fingers need an explicit entry);
/// - pairs in ArticulatedCollisionOptions::ignored_pairs are never checked (SRDF
///   `disable_collisions`).
/// The result is exposed by self_pairs().
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/model/kinematic_tree.h>
#include <pliant/model/triangle_mesh.h>

namespace pliant::collision {

/// What ArticulatedCollisionChecker checks besides the environment.
struct ArticulatedCollisionOptions {
  /// Check link pairs against each other (see the file comment for the pairs).
  bool self_collision = true;
  /// Link-name pairs never checked against each other (order within a pair does not matter).
  std::vector<std::pair<std::string, std::string>> ignored_pairs;
};

/// A colliding pair: two links, or a link and the environment.
struct LinkCollision {
  /// Index into tree.links() of the first link (the lower index of a link pair).
  int link = -1;
  /// Index of the other link, or kEnvironment.
  int other = -1;
  std::string link_name;   ///< Name of `link`.
  std::string other_name;  ///< Name of `other`, or "environment".

  /// `other` for a collision with the environment mesh.
  static constexpr int kEnvironment = -1;
};

/// Per-link rigid meshes of a kinematic tree against each other and a fixed environment mesh.
/// Immutable after construction; safe to query from several threads at once (each query builds
/// its own FCL objects around the shared, read-only hierarchies).
class ArticulatedCollisionChecker final {
 public:
  /// Builds one hierarchy per link with triangles and one for the environment.
  /// @param tree the robot (names and joints are copied; the tree need not outlive this);
  /// @param link_meshes_L one mesh per link of `tree`, in that link's frame; an empty mesh
  ///        means the link has no rigid geometry;
  /// @param environment_W rigid environment in the world frame; may be empty.
  /// @throws std::invalid_argument if link_meshes_L has the wrong size, for an invalid mesh
  ///         (non-finite vertex, index out of range; the message names the link), and for an
  ///         ignored pair naming an unknown link or the same link twice.
  ArticulatedCollisionChecker(const model::KinematicTree& tree, const std::vector<model::TriangleMesh>& link_meshes_L,
                              const model::TriangleMesh& environment_W, const ArticulatedCollisionOptions& options = {});

  /// True iff some checked link pair, or some link and the environment, touch or intersect at
  /// the link poses X_WL (indexed as tree.links(), e.g. model::KinematicData::X_WL). A
  /// non-finite pose of a link with geometry collides.
  /// @throws std::invalid_argument if X_WL does not have one pose per link.
  bool Collides(const std::vector<Eigen::Isometry3d>& X_WL) const;

  /// The first colliding pair in the order of self_pairs(), then links with geometry against
  /// the environment in link order; nullopt if nothing collides. A non-finite pose reports its
  /// link against itself. @throws std::invalid_argument as Collides.
  std::optional<LinkCollision> FindCollision(const std::vector<Eigen::Isometry3d>& X_WL) const;

  /// Every colliding pair, in the order of FindCollision. @throws std::invalid_argument as Collides.
  std::vector<LinkCollision> FindCollisions(const std::vector<Eigen::Isometry3d>& X_WL) const;

  /// The link pairs (a < b, indices into tree.links()) checked for self-collision, sorted;
  /// empty when self-collision is off.
  const std::vector<std::pair<int, int>>& self_pairs() const;
  /// Indices of the links with geometry, ascending (each is checked against the environment).
  const std::vector<int>& geometry_links() const;
  /// Name of link i. @pre 0 <= i < num_links().
  const std::string& link_name(int i) const;
  /// Number of links (the tree's).
  int num_links() const;
  /// Number of environment triangles.
  std::size_t num_environment_triangles() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

/// The self-collision pairs of `tree` for links whose `has_geometry` entry is true, by the
/// rules of the file comment (fixed-joint bodies, adjacency, ignored pairs), sorted (a < b).
/// Exposed for callers that check pairs with another method. @throws std::invalid_argument
/// for a size mismatch or a bad ignored pair (unknown link, the same link twice).
std::vector<std::pair<int, int>> ComputeSelfCollisionPairs(
    const model::KinematicTree& tree, const std::vector<bool>& has_geometry,
    const std::vector<std::pair<std::string, std::string>>& ignored_pairs);

}  // namespace pliant::collision
