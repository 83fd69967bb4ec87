// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// FCL bounding-volume hierarchies of our triangle meshes, shared by the collision layer's
/// checkers (private to src/collision: FCL stays out of public headers).
#pragma once

#include <memory>
#include <vector>

#include <fcl/fcl.h>

#include <pliant/model/triangle_mesh.h>

namespace pliant::collision::internal {

/// The hierarchy every checker uses: OBBRSS (tight OBBs for overlap, RSS for distance).
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

/// The mesh as one FCL sub-model (vertices in the mesh's own frame).
inline std::shared_ptr<const Bvh> MakeBvh(const model::TriangleMesh& mesh) {
  auto bvh = std::make_shared<Bvh>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]),
                           static_cast<std::size_t>(t[2]));
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

}  // namespace pliant::collision::internal
