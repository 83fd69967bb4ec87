// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Construction of the broad phase's bounding-sphere hierarchy.

#include <pliant/deform/internal/body_sphere_tree.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Core>

namespace pliant::deform::internal {
namespace {

void Build(const PointBody& body, std::vector<int>& order, int begin, int end, int leaf_size,
           std::vector<SphereNode>& nodes) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int k = begin; k < end; ++k) {
    const Eigen::Vector3d p = body.point(order[k]);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d c = 0.5 * (lo + hi);
  double r = 0.0;
  for (int k = begin; k < end; ++k) r = std::max(r, (body.point(order[k]) - c).norm());
  const int self = static_cast<int>(nodes.size());
  SphereNode node{};
  for (int a = 0; a < 3; ++a) node.center[a] = static_cast<float>(c[a]);
  // Round the radius up past the float centre's error, so containment holds in floats too.
  node.radius = static_cast<float>(r * (1.0 + 1e-5) + 1e-7 * (1.0 + c.norm()));
  node.begin = begin;
  node.end = end;
  node.leaf = end - begin <= leaf_size;
  node.descend_limit = -INFINITY;
  nodes.push_back(node);
  if (!node.leaf) {
    int axis;
    (hi - lo).maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](int a, int b) {
      const double pa = body.point(a)[axis], pb = body.point(b)[axis];
      return pa < pb || (pa == pb && a < b);
    });
    Build(body, order, begin, mid, leaf_size, nodes);
    Build(body, order, mid, end, leaf_size, nodes);
    float limit = INFINITY;
    for (std::size_t k = self + 1; k < nodes.size(); ++k) {
      const SphereNode& d = nodes[k];
      const float dist = std::sqrt(Eigen::Vector3f(d.center[0] - node.center[0], d.center[1] - node.center[1],
                                                   d.center[2] - node.center[2])
                                       .squaredNorm());
      limit = std::min(limit, d.radius - dist);
    }
    nodes[self].descend_limit = limit;
  }
  nodes[self].next = static_cast<std::int32_t>(nodes.size());
}

}  // namespace

BodySphereTree BuildBodySphereTree(const PointBody& body, int leaf_size) {
  BodySphereTree tree;
  const int n = body.size();
  if (n == 0) return tree;
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  Build(body, order, 0, n, leaf_size, tree.nodes);
  for (std::vector<float>* v : {&tree.x, &tree.y, &tree.z, &tree.d, &tree.s}) v->reserve(n);
  for (int i : order) {
    tree.x.push_back(body.x()[i]);
    tree.y.push_back(body.y()[i]);
    tree.z.push_back(body.z()[i]);
    tree.d.push_back(body.deformability()[i]);
    tree.s.push_back(body.sensitivity()[i]);
  }
  return tree;
}

}  // namespace pliant::deform::internal
