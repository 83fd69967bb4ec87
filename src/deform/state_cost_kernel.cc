// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// EvaluateState's body: the broad phase over the body's sphere tree and the scalar and 4-lane
/// narrow-phase loops (the AVX2 loop is in state_cost_kernel_avx2.cc).

#include <pliant/deform/internal/state_cost_kernel.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/deform/internal/body_sphere_tree.h>

#include "state_cost_kernel_avx2.h"

namespace pliant::deform::internal {
namespace {

const char* PathName(StateKernelPath path) {
  switch (path) {
    case StateKernelPath::kBest: return "kBest";
    case StateKernelPath::kScalar: return "kScalar";
    case StateKernelPath::kLanes4: return "kLanes4";
    case StateKernelPath::kAvx2: return "kAvx2";
  }
  return "unknown";
}

/// kBest resolved once for this machine.
StateKernelPath BestPath() {
  static const StateKernelPath best = Avx2StateKernelAvailable()  ? StateKernelPath::kAvx2
                                      : PLIANT_DEFORM_VECTOR_KERNEL ? StateKernelPath::kLanes4
                                                                    : StateKernelPath::kScalar;
  return best;
}

/// A concrete path (not kBest), after checking it can run here.
StateKernelPath Resolve(StateKernelPath path) {
  if (path == StateKernelPath::kBest) return BestPath();
  if (!StateKernelPathAvailable(path))
    throw std::invalid_argument(std::string("state cost kernel path ") + PathName(path) +
                                " is not available on this build or CPU");
  return path;
}

/// RunStateKernel with a resolved path: SIMD lanes, then the scalar tail.
inline void RunResolved(StateKernelPath path, const StateKernelInput& in, StateKernelSums* sums) {
  if (path == StateKernelPath::kAvx2) {
    Avx2StateKernel(in, sums);
  } else if (path == StateKernelPath::kLanes4) {
#if PLIANT_DEFORM_VECTOR_KERNEL
    VectorStateKernel<Float4, Int4>(in, ScalarGather{}, sums);
#endif
  }
  ScalarStateKernel(in, sums);  // the last n mod lanes points (all of them on the scalar path)
}

/// Runs the narrow phase over points [begin, end) of the sphere tree's arrays; returns false if
/// the state is already infeasible.
inline bool EvaluatePointRun(const StateKernelInput& all, int begin, int end, StateKernelPath path,
                             StateKernelSums* total) {
  StateKernelInput in = all;
  in.x += begin, in.y += begin, in.z += begin, in.d += begin, in.s += begin;
  in.n = end - begin;
  StateKernelSums sums;
  RunResolved(path, in, &sums);
  total->sum += sums.sum;
  total->infeasible += sums.infeasible;
  total->outside += sums.outside;
  return sums.infeasible == 0 && !(in.outside_is_fatal && sums.outside > 0);
}

}  // namespace

bool StateKernelPathAvailable(StateKernelPath path) {
  switch (path) {
    case StateKernelPath::kBest:
    case StateKernelPath::kScalar: return true;
    case StateKernelPath::kLanes4: return PLIANT_DEFORM_VECTOR_KERNEL != 0;
    case StateKernelPath::kAvx2: return Avx2StateKernelAvailable();
  }
  return false;
}

void RunStateKernel(StateKernelPath path, const StateKernelInput& in, StateKernelSums* sums) {
  RunResolved(Resolve(path), in, sums);
}

/// Broad phase: a node of the body's sphere tree (centre c, radius r) is skipped when its
/// sphere lies inside the grid and the distance field at the cell holding c (read from the
/// byte-per-cell clearance field, rounded down to half cells, so never larger than the SDF) exceeds
/// r + √3·res: every point of the node is within r of c, a point's cell centre within
/// (√3/2)·res of the point, and c's cell centre within (√3/2)·res of c, so no point can share
/// a cell with material (non-material cells cost 0 and are feasible, Eq. 3.1). Skipping is
/// therefore exact; only the summation order of the remaining points changes.
StateCost EvaluateStateKernel(const DeformationCostModel& model, const Eigen::Isometry3d& X_WB, StateKernelPath path) {
  path = Resolve(path);
  StateCost result;
  if (!X_WB.matrix().allFinite()) {
    result.feasible = false;
    return result;
  }
  const BodySphereTree& tree = *model.body_tree_;
  const grid::GridGeometry& g = model.environment().geometry();
  const CellTransform cells(g, X_WB);
  const StateKernelInput in{cells,
                            model.environment().data(),
                            tree.x.data(),
                            tree.y.data(),
                            tree.z.data(),
                            tree.d.data(),
                            tree.s.data(),
                            static_cast<int>(tree.x.size()),
                            model.out_of_bounds_voxel(),
                            model.params().out_of_bounds == OutOfBoundsPolicy::kInfeasible};
  const std::uint8_t* clearance_half_cells = model.clearance_->data();
  const float inv_res = static_cast<float>(1.0 / g.resolution());
  constexpr float kSqrt3 = 1.7320508f, kSlack = 1e-3f;  // cells
  StateKernelSums sums;
  bool feasible = true;
  // Pending points [run_begin, run_end). Depth-first order keeps run_end == node.begin for
  // every node visited, so taken nodes extend the run and only a skip ends it.
  int run_begin = 0, run_end = 0;
  const auto flush = [&]() {
    if (run_end > run_begin) feasible = EvaluatePointRun(in, run_begin, run_end, path, &sums);
    run_begin = run_end;
  };
  const int num_nodes = static_cast<int>(tree.nodes.size());
  for (int i = 0; i < num_nodes && feasible;) {
    const SphereNode& node = tree.nodes[i];
    const float* c = node.center;
    const float u[3] = {cells.a[0] * c[0] + cells.a[1] * c[1] + cells.a[2] * c[2] + cells.b[0],
                        cells.a[3] * c[0] + cells.a[4] * c[1] + cells.a[5] * c[2] + cells.b[1],
                        cells.a[6] * c[0] + cells.a[7] * c[1] + cells.a[8] * c[2] + cells.b[2]};
    const float rho = node.radius * inv_res + kSlack;  // cells
    bool inside = true;
    for (int a = 0; a < 3; ++a) inside = inside && u[a] - rho >= 0.0f && u[a] + rho < cells.n[a];
    float clearance = -INFINITY;  // cells
    if (inside) {
      const std::int32_t linear = static_cast<std::int32_t>(u[0]) + cells.nx * static_cast<std::int32_t>(u[1]) +
                                  cells.nxy * static_cast<std::int32_t>(u[2]);
      clearance = 0.5f * static_cast<float>(clearance_half_cells[linear]);
    }
    if (inside && clearance > rho + kSqrt3) {  // nothing of this subtree can touch material
      flush();
      run_begin = run_end = node.end;
      i = node.next;
    } else if (node.leaf || (inside && clearance <= node.descend_limit * inv_res - kSlack)) {
      run_end = node.end;  // the whole subtree: no descendant could be skipped
      i = node.next;
    } else {
      ++i;
    }
  }
  if (feasible) flush();
  result.num_infeasible_points = sums.infeasible;
  result.num_out_of_bounds_points = sums.outside;
  result.feasible = feasible && sums.infeasible == 0 && !(in.outside_is_fatal && sums.outside > 0);
  result.cost = result.feasible ? sums.sum : 0.0;
  return result;
}

}  // namespace pliant::deform::internal
