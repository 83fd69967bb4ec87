// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of mesh_collision_checker.h with FCL 0.7.
#include <pliant/collision/mesh_collision_checker.h>

#include <algorithm>
#include <vector>

#include <fcl/fcl.h>

#include <pliant/core/error.h>

#include "fcl_bvh.h"

namespace pliant::collision {
using internal::Bvh;
using internal::MakeBvh;

struct MeshCollisionChecker::Impl {
  std::shared_ptr<const Bvh> robot;        // body frame
  std::shared_ptr<const Bvh> environment;  // world frame; null when it has no triangles
  std::size_t environment_triangles = 0;

  // FCL's CollisionObject wants a non-const geometry pointer but only reads it in queries.
  fcl::CollisionObjectd Robot(const Eigen::Isometry3d& X_WB) const {
    return fcl::CollisionObjectd(std::const_pointer_cast<Bvh>(robot), X_WB);
  }
  fcl::CollisionObjectd Environment() const {
    return fcl::CollisionObjectd(std::const_pointer_cast<Bvh>(environment), fcl::Transform3d::Identity());
  }
};

MeshCollisionChecker::MeshCollisionChecker(const model::TriangleMesh& robot_B,
                                           const model::TriangleMesh& environment_W) {
  model::ValidateTriangleMesh(robot_B, "MeshCollisionChecker robot");
  model::ValidateTriangleMesh(environment_W, "MeshCollisionChecker environment");
  PLIANT_THROW_UNLESS(robot_B.num_triangles() > 0, "MeshCollisionChecker: the robot mesh has no triangles");
  auto impl = std::make_shared<Impl>();
  impl->robot = MakeBvh(robot_B);
  impl->environment_triangles = environment_W.num_triangles();
  if (impl->environment_triangles > 0) impl->environment = MakeBvh(environment_W);
  impl_ = std::move(impl);
}

bool MeshCollisionChecker::Collides(const Eigen::Isometry3d& X_WB) const {
  if (!X_WB.matrix().allFinite()) return true;
  if (!impl_->environment) return false;
  const fcl::CollisionObjectd robot = impl_->Robot(X_WB), environment = impl_->Environment();
  const fcl::CollisionRequestd request(1, false);
  fcl::CollisionResultd result;
  fcl::collide(&robot, &environment, request, result);
  return result.isCollision();
}

double MeshCollisionChecker::MaxContactDepth(const Eigen::Isometry3d& X_WB, int max_contacts) const {
  PLIANT_THROW_UNLESS(max_contacts >= 1, "MaxContactDepth: max_contacts must be >= 1, got " << max_contacts);
  PLIANT_THROW_UNLESS(X_WB.matrix().allFinite(), "MaxContactDepth: the pose is not finite");
  if (!impl_->environment) return 0.0;
  const fcl::CollisionObjectd robot = impl_->Robot(X_WB), environment = impl_->Environment();
  const fcl::CollisionRequestd request(static_cast<std::size_t>(max_contacts), true);
  fcl::CollisionResultd result;
  fcl::collide(&robot, &environment, request, result);
  double depth = 0.0;
  for (std::size_t i = 0; i < result.numContacts(); ++i)
    depth = std::max(depth, result.getContact(i).penetration_depth);
  return depth;
}

double MeshCollisionChecker::Distance(const Eigen::Isometry3d& X_WB) const {
  PLIANT_THROW_UNLESS(X_WB.matrix().allFinite(), "Distance: the pose is not finite");
  if (!impl_->environment) return std::numeric_limits<double>::infinity();
  const fcl::CollisionObjectd robot = impl_->Robot(X_WB), environment = impl_->Environment();
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(&robot, &environment, request, result);
  return std::max(0.0, result.min_distance);
}

std::size_t MeshCollisionChecker::num_environment_triangles() const { return impl_->environment_triangles; }

}  // namespace pliant::collision
