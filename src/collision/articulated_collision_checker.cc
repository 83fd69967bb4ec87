// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of articulated_collision_checker.h with FCL 0.7.
#include <pliant/collision/articulated_collision_checker.h>

#include <algorithm>
#include <set>

#include <fcl/fcl.h>

#include <pliant/core/error.h>

#include "fcl_bvh.h"

namespace pliant::collision {
namespace {

using internal::Bvh;
using internal::MakeBvh;

bool Touch(const Bvh& a, const Eigen::Isometry3d& X_WA, const Bvh& b, const Eigen::Isometry3d& X_WB) {
  const fcl::CollisionRequestd request(1, false);
  fcl::CollisionResultd result;
  fcl::collide(&a, X_WA, &b, X_WB, request, result);
  return result.isCollision();
}

}  // namespace

std::vector<std::pair<int, int>> ComputeSelfCollisionPairs(
    const model::KinematicTree& tree, const std::vector<bool>& has_geometry,
    const std::vector<std::pair<std::string, std::string>>& ignored_pairs) {
  const int n = tree.num_links();
  PLIANT_THROW_UNLESS(static_cast<int>(has_geometry.size()) == n, "ComputeSelfCollisionPairs: has_geometry has "
                                                                      << has_geometry.size() << " entries, tree '"
                                                                      << tree.name() << "' has " << n << " links");
  std::set<std::pair<int, int>> ignored;
  for (const auto& ignored_pair : ignored_pairs) {
    const std::string& first = ignored_pair.first;  // not a structured binding: C++17 lambdas
    const std::string& second = ignored_pair.second;  // cannot capture those (clang rejects it)
    auto find = [&](const std::string& name) {
      const int index = tree.FindLink(name);
      PLIANT_THROW_UNLESS(index >= 0, "ignored pair (" << first << ", " << second << "): robot '" << tree.name()
                                                       << "' has no link '" << name << "'");
      return index;
    };
    const int a = find(first), b = find(second);
    PLIANT_THROW_UNLESS(a != b, "ignored pair (" << first << ", " << second << ") names link '" << first << "' twice");
    ignored.emplace(std::min(a, b), std::max(a, b));
  }
  // Bodies: links welded by fixed joints (topological order: a parent's body is known first).
  std::vector<int> body(static_cast<std::size_t>(n), 0), parent_body(static_cast<std::size_t>(n), -1);
  std::vector<bool> body_geometry(static_cast<std::size_t>(n), false);
  int bodies = 1;
  for (const model::Joint& j : tree.joints()) {
    if (j.is_moving()) {
      body[j.child_link] = bodies;
      parent_body[bodies] = body[j.parent_link];
      ++bodies;
    } else {
      body[j.child_link] = body[j.parent_link];
    }
  }
  for (int l = 0; l < n; ++l)
    if (has_geometry[l]) body_geometry[body[l]] = true;
  // adjacent[b]: bodies up the chain from b reached through geometry-less bodies only.
  std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(bodies));
  for (int b = 0; b < bodies; ++b)
    for (int p = parent_body[b]; p >= 0; p = parent_body[p]) {
      adjacent[b].push_back(p);
      if (body_geometry[p]) break;
    }
  auto is_adjacent = [&](int a, int b) {
    const auto& up_a = adjacent[a];
    const auto& up_b = adjacent[b];
    return std::find(up_a.begin(), up_a.end(), b) != up_a.end() || std::find(up_b.begin(), up_b.end(), a) != up_b.end();
  };
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < n; ++a) {
    if (!has_geometry[a]) continue;
    for (int b = a + 1; b < n; ++b) {
      if (!has_geometry[b] || body[a] == body[b] || is_adjacent(body[a], body[b])) continue;
      if (ignored.count({a, b}) == 0) pairs.emplace_back(a, b);
    }
  }
  return pairs;
}

struct ArticulatedCollisionChecker::Impl {
  std::vector<std::string> names;
  std::vector<std::shared_ptr<const Bvh>> links;  // link frame; null without geometry
  std::vector<Eigen::Vector3d> centers_L;         // bounding-sphere centres
  std::vector<double> radii;                      // bounding-sphere radii
  std::vector<int> geometry_links;
  std::vector<std::pair<int, int>> pairs;
  std::shared_ptr<const Bvh> environment;  // world frame; null without triangles
  std::size_t environment_triangles = 0;

  LinkCollision Make(int a, int b) const {
    return LinkCollision{a, b, names[static_cast<std::size_t>(a)],
                         b == LinkCollision::kEnvironment ? std::string("environment") : names[static_cast<std::size_t>(b)]};
  }

  // Visits colliding pairs in the documented order until visit returns false.
  template <typename Visit>
  void Query(const std::vector<Eigen::Isometry3d>& X_WL, Visit&& visit) const {
    PLIANT_THROW_UNLESS(X_WL.size() == names.size(), "ArticulatedCollisionChecker: " << X_WL.size()
                                                                                     << " link poses for "
                                                                                     << names.size() << " links");
    for (int l : geometry_links)
      if (!X_WL[static_cast<std::size_t>(l)].matrix().allFinite() && !visit(Make(l, l))) return;
    for (const auto& [a, b] : pairs) {
      const Eigen::Isometry3d& X_WA = X_WL[static_cast<std::size_t>(a)];
      const Eigen::Isometry3d& X_WB = X_WL[static_cast<std::size_t>(b)];
      if (!X_WA.matrix().allFinite() || !X_WB.matrix().allFinite()) continue;  // reported above
      const double reach = radii[static_cast<std::size_t>(a)] + radii[static_cast<std::size_t>(b)];
      if ((X_WA * centers_L[static_cast<std::size_t>(a)] - X_WB * centers_L[static_cast<std::size_t>(b)]).squaredNorm() >
          reach * reach)
        continue;
      if (Touch(*links[static_cast<std::size_t>(a)], X_WA, *links[static_cast<std::size_t>(b)], X_WB) &&
          !visit(Make(a, b)))
        return;
    }
    if (!environment) return;
    for (int l : geometry_links) {
      const Eigen::Isometry3d& X_W = X_WL[static_cast<std::size_t>(l)];
      if (!X_W.matrix().allFinite()) continue;
      if (Touch(*links[static_cast<std::size_t>(l)], X_W, *environment, Eigen::Isometry3d::Identity()) &&
          !visit(Make(l, LinkCollision::kEnvironment)))
        return;
    }
  }
};

ArticulatedCollisionChecker::ArticulatedCollisionChecker(const model::KinematicTree& tree,
                                                         const std::vector<model::TriangleMesh>& link_meshes_L,
                                                         const model::TriangleMesh& environment_W,
                                                         const ArticulatedCollisionOptions& options) {
  const int n = tree.num_links();
  PLIANT_THROW_UNLESS(static_cast<int>(link_meshes_L.size()) == n, "ArticulatedCollisionChecker: "
                                                                       << link_meshes_L.size() << " link meshes for the "
                                                                       << n << " links of tree '" << tree.name() << "'");
  auto impl = std::make_shared<Impl>();
  std::vector<bool> has_geometry(static_cast<std::size_t>(n), false);
  impl->links.resize(static_cast<std::size_t>(n));
  impl->centers_L.assign(static_cast<std::size_t>(n), Eigen::Vector3d::Zero());
  impl->radii.assign(static_cast<std::size_t>(n), 0.0);
  for (int l = 0; l < n; ++l) {
    const model::TriangleMesh& mesh = link_meshes_L[static_cast<std::size_t>(l)];
    impl->names.push_back(tree.link(l).name);
    model::ValidateTriangleMesh(mesh, "ArticulatedCollisionChecker: mesh of link '" + tree.link(l).name + "'");
    if (mesh.num_triangles() == 0) continue;
    has_geometry[static_cast<std::size_t>(l)] = true;
    impl->geometry_links.push_back(l);
    impl->links[static_cast<std::size_t>(l)] = MakeBvh(mesh);
    const Eigen::Vector3d center = model::ComputeBounds(mesh).center();
    double radius = 0.0;
    for (const Eigen::Vector3i& t : mesh.triangles)
      for (int c = 0; c < 3; ++c) radius = std::max(radius, (mesh.vertices[static_cast<std::size_t>(t[c])] - center).norm());
    impl->centers_L[static_cast<std::size_t>(l)] = center;
    impl->radii[static_cast<std::size_t>(l)] = radius * (1.0 + 1e-9) + 1e-12;  // round-off slack
  }
  // Validate the ignored pairs even when self-collision is off (a typo is an error either way).
  std::vector<std::pair<int, int>> pairs = ComputeSelfCollisionPairs(tree, has_geometry, options.ignored_pairs);
  if (options.self_collision) impl->pairs = std::move(pairs);
  model::ValidateTriangleMesh(environment_W, "ArticulatedCollisionChecker environment");
  impl->environment_triangles = environment_W.num_triangles();
  if (impl->environment_triangles > 0) impl->environment = MakeBvh(environment_W);
  impl_ = std::move(impl);
}

bool ArticulatedCollisionChecker::Collides(const std::vector<Eigen::Isometry3d>& X_WL) const {
  bool collides = false;
  impl_->Query(X_WL, [&](const LinkCollision&) { return !(collides = true); });
  return collides;
}

std::optional<LinkCollision> ArticulatedCollisionChecker::FindCollision(const std::vector<Eigen::Isometry3d>& X_WL) const {
  std::optional<LinkCollision> first;
  impl_->Query(X_WL, [&](LinkCollision c) {
    first = std::move(c);
    return false;
  });
  return first;
}

std::vector<LinkCollision> ArticulatedCollisionChecker::FindCollisions(const std::vector<Eigen::Isometry3d>& X_WL) const {
  std::vector<LinkCollision> all;
  impl_->Query(X_WL, [&](LinkCollision c) {
    all.push_back(std::move(c));
    return true;
  });
  return all;
}

const std::vector<std::pair<int, int>>& ArticulatedCollisionChecker::self_pairs() const { return impl_->pairs; }
const std::vector<int>& ArticulatedCollisionChecker::geometry_links() const { return impl_->geometry_links; }
const std::string& ArticulatedCollisionChecker::link_name(int i) const {
  return impl_->names[static_cast<std::size_t>(i)];
}
int ArticulatedCollisionChecker::num_links() const { return static_cast<int>(impl_->names.size()); }
std::size_t ArticulatedCollisionChecker::num_environment_triangles() const { return impl_->environment_triangles; }

}  // namespace pliant::collision
