// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Broad phase of EvaluateState: a bounding-sphere hierarchy over the body's points, tested
/// against the environment's distance field so that groups of points that cannot touch
/// material are skipped without a gather. Exact: it never changes a result, only the order in
/// which the remaining points are summed. Built in src/deform/body_sphere_tree.cc. Not API.
/// @cond internal
#pragma once

#include <cstdint>
#include <vector>

#include <pliant/deform/point_body.h>

namespace pliant::deform::internal {

/// One node of the hierarchy, in depth-first order. Its points are [begin, end) of the tree's
/// arrays; `next` is the index of the first node after its subtree.
struct SphereNode {
  float center[3];   ///< Body frame, metres.
  float radius;      ///< Every point of the node is within `radius` of `center`.
  /// min over strict descendants d of (radius_d − |center_d − center|): if the distance field
  /// at this node's centre is at most this, no descendant can pass the skip test (the field is
  /// 1-Lipschitz), so the subtree is processed without further tests. −inf for leaves.
  float descend_limit;
  std::int32_t begin, end, next;
  bool leaf;
};

/// The body's points reordered so that every node's points are contiguous.
struct BodySphereTree {
  std::vector<float> x, y, z, d, s;  ///< Structure of arrays in tree order.
  std::vector<SphereNode> nodes;     ///< Depth-first; nodes[0] is the root.
};

/// Splits at the median of the longest axis until a node holds at most `leaf_size` points
/// (64 measured best on the cube benchmarks: smaller leaves skip more but test more).
BodySphereTree BuildBodySphereTree(const PointBody& body, int leaf_size = 64);

}  // namespace pliant::deform::internal

/// @endcond
