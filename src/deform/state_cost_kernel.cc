// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// EvaluateState's body: the broad phase over the body's sphere tree and the scalar and 4-lane
/// narrow-phase loops (the AVX2 loop is in state_cost_kernel_avx2.cc).

#include <pliant/deform/internal/state_cost_kernel.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>
#include <optional>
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
  // The AVX2 gather indexes 32-bit words: 3·linear must fit int32, i.e. at most kMaxAvx2Cells
  // cells; larger grids take the 4-lane path (same results, see the kernel header).
  if (path == StateKernelPath::kAvx2 &&
      static_cast<std::int64_t>(in.cells.nxy) * static_cast<std::int64_t>(in.cells.n[2]) > kMaxAvx2Cells)
    path = PLIANT_DEFORM_VECTOR_KERNEL ? StateKernelPath::kLanes4 : StateKernelPath::kScalar;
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

namespace {

/// Broad phase: a node of the body's sphere tree (centre c, radius r) is skipped when its
/// sphere lies inside the grid and the distance field at the cell holding c (read from the
/// byte-per-cell clearance field, rounded down to half cells, so never larger than the SDF) exceeds
/// r + √3·res: every point of the node is within r of c, a point's cell centre within
/// (√3/2)·res of the point, and c's cell centre within (√3/2)·res of c, so no point can share
/// a cell with material (non-material cells cost 0, are feasible and deform nothing, Eq. 3.1).
/// Skipping is therefore exact. Calls `run(begin, end)` on each maximal run of tree-order points
/// that is not skipped, in order, until it returns false.
template <typename Run>
void ForEachUnskippedRun(const grid::GridGeometry& g, const std::uint8_t* clearance_half_cells,
                         const BodySphereTree& tree, const CellTransform& cells, Run&& run) {
  const float inv_res = static_cast<float>(1.0 / g.resolution());
  constexpr float kSqrt3 = 1.7320508f, kSlack = 1e-3f;  // cells
  // Pending points [run_begin, run_end). Depth-first order keeps run_end == node.begin for
  // every node visited, so taken nodes extend the run and only a skip ends it.
  int run_begin = 0, run_end = 0;
  bool go_on = true;
  const auto flush = [&]() {
    if (run_end > run_begin) go_on = run(run_begin, run_end);
    run_begin = run_end;
  };
  const int num_nodes = static_cast<int>(tree.nodes.size());
  for (int i = 0; i < num_nodes && go_on;) {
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
  if (go_on) flush();
}

}  // namespace

StateCost EvaluateStateKernel(const DeformationCostModel& model, const Eigen::Isometry3d& X_WB, StateKernelPath path) {
  path = Resolve(path);
  StateCost result;
  if (!X_WB.matrix().allFinite()) {
    result.feasible = false;
    return result;
  }
  const BodySphereTree& tree = *model.body_tree_;
  const CellTransform cells(model.environment().geometry(), X_WB);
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
  StateKernelSums sums;
  bool feasible = true;
  ForEachUnskippedRun(model.environment().geometry(), model.clearance_->data(), tree, cells, [&](int begin, int end) {
    feasible = EvaluatePointRun(in, begin, end, path, &sums);
    return feasible;
  });
  result.num_infeasible_points = sums.infeasible;
  result.num_out_of_bounds_points = sums.outside;
  // A total past the float range is infeasible on every path: the SIMD paths sum in float lanes,
  // which overflow to inf there, while the scalar path sums in double; one rule keeps them agreeing.
  result.feasible = feasible && sums.infeasible == 0 && !(in.outside_is_fatal && sums.outside > 0) &&
                    sums.sum <= static_cast<double>(FLT_MAX);
  result.cost = result.feasible ? sums.sum : 0.0;
  return result;
}

namespace {

// The calling thread's bitmap of RemovedCells, grown on demand and zero between uses.
std::vector<std::uint64_t>& ThreadRemovedBits() {
  thread_local std::vector<std::uint64_t> bits;
  return bits;
}

}  // namespace

RemovedCells::RemovedCells(std::int64_t num_cells) {
  std::vector<std::uint64_t>& bits = ThreadRemovedBits();
  const std::size_t words = static_cast<std::size_t>(num_cells + 63) / 64;
  if (bits.size() < words) bits.resize(words, 0);
  bits_ = bits.data();
}

RemovedCells::~RemovedCells() {
  for (const std::int64_t cell : cells_) bits_[static_cast<std::uint64_t>(cell) >> 6] = 0;
}

namespace {

/// What SweptStateKernel reads for one state.
struct SweptInput {
  const CellTransform& cells;
  const BodySphereTree& tree;
  const DeformationVoxel* env;
  DeformationVoxel outside;
  bool outside_infeasible;
  const RemovedCells& removed;
};

/// Points [begin, end) one at a time (the reference the 4-lane loop must match).
inline bool SweptScalar(const SweptInput& in, int begin, int end, double* cost, std::vector<std::int64_t>* touched) {
  const float empty_d = DeformationVoxel::Empty().deformability;
  for (int i = begin; i < end; ++i) {
    std::int32_t linear;
    const bool inside = in.cells.Cell(in.tree.x[i], in.tree.y[i], in.tree.z[i], &linear);
    if (!inside && in.outside_infeasible) return false;
    const DeformationVoxel& e = inside ? in.env[linear] : in.outside;
    const float d = e.deformability, s = e.sensitivity;
    const bool material = !(d == empty_d && s == 0.0f);  // DeformationVoxel::is_material
    // Only material is ever removed. A removed cell costs nothing more (whichever side deformed
    // there was charged once), but a rigid one still blocks rigid points.
    const bool gone = inside && material && in.removed.contains(linear);
    float c;
    int bad;
    PairCostKernel(d, s, in.tree.d[i], in.tree.s[i], &c, &bad);
    if (gone) {
      c = 0.0f;
      bad = d == 0.0f && in.tree.d[i] == 0.0f;
    }
    if (bad) return false;
    *cost += c;
    // Only body material deforms a cell; empty lattice points pass without removing it.
    if (inside && !gone && material && !(in.tree.d[i] == empty_d && in.tree.s[i] == 0.0f)) touched->push_back(linear);
  }
  return true;
}

#if PLIANT_DEFORM_VECTOR_KERNEL
inline bool AnyLane(const Int4& m) {
  std::uint64_t w[2];
  std::memcpy(w, &m, sizeof w);
  return (w[0] | w[1]) != 0;
}

/// SweptScalar over whole blocks of 4 points (cells, gathers and Eq. 3.1 in lanes; the removed
/// cells looked up per lane, only for lanes in material); returns the first point not done in
/// *next, or false if the state is infeasible.
inline bool SweptLanes4(const SweptInput& in, int begin, int end, double* cost, std::vector<std::int64_t>* touched,
                        int* next) {
  const Float4 outside_d = Float4{} + in.outside.deformability, outside_s = Float4{} + in.outside.sensitivity;
  const Int4 fatal_outside = Int4{} - (in.outside_infeasible ? 1 : 0);
  const bool any_removed = in.removed.size() > 0;
  int i = begin;
  for (; i + 4 <= end; i += 4) {
    Float4 x, y, z, bd, bs;
    std::memcpy(&x, in.tree.x.data() + i, sizeof x);
    std::memcpy(&y, in.tree.y.data() + i, sizeof y);
    std::memcpy(&z, in.tree.z.data() + i, sizeof z);
    std::memcpy(&bd, in.tree.d.data() + i, sizeof bd);
    std::memcpy(&bs, in.tree.s.data() + i, sizeof bs);
    Int4 linear, inside;
    in.cells.CellOf(x, y, z, &linear, &inside);
    if (AnyLane((inside == 0) & fatal_outside)) return false;
    Float4 de, se;
    ScalarGather{}(in.env, linear, &de, &se);
    de = inside ? de : outside_d;
    se = inside ? se : outside_s;
    const Int4 candidate = inside & ~((de == 1.0f) & (se == 0.0f));  // in material inside the grid
    Int4 gone = {};
    if (any_removed && AnyLane(candidate))
      for (int k = 0; k < 4; ++k) gone[k] = candidate[k] && in.removed.contains(linear[k]) ? -1 : 0;
    Float4 c;
    Int4 bad;
    PairCostKernel(de, se, bd, bs, &c, &bad);
    // A removed cell costs nothing more; a removed rigid cell still blocks rigid points.
    c = gone ? Float4{} : c;
    bad = gone ? ((de == 0.0f) & (bd == 0.0f)) : bad;
    if (AnyLane(bad)) return false;
    *cost += static_cast<double>(c[0]) + c[1] + c[2] + c[3];
    const Int4 deforms = candidate & ~gone & ~((bd == 1.0f) & (bs == 0.0f));
    if (AnyLane(deforms))
      for (int k = 0; k < 4; ++k)
        if (deforms[k]) touched->push_back(linear[k]);
  }
  *next = i;
  return true;
}
#endif

}  // namespace

bool SweptStateKernel(const DeformationCostModel& model, const Eigen::Isometry3d& X_WB, const RemovedCells& removed,
                      double* cost, std::vector<std::int64_t>* touched) {
  if (!X_WB.matrix().allFinite()) return false;
  const BodySphereTree& tree = *model.body_tree_;
  const CellTransform cells(model.environment().geometry(), X_WB);
  const SweptInput in{cells,
                      tree,
                      model.environment().data(),
                      model.out_of_bounds_voxel(),
                      model.params().out_of_bounds == OutOfBoundsPolicy::kInfeasible,
                      removed};
  static_assert(DeformationVoxel::Empty().deformability == 1.0f, "SweptLanes4 writes Empty's D as 1");
  bool feasible = true;
  ForEachUnskippedRun(model.environment().geometry(), model.clearance_->data(), tree, cells, [&](int begin, int end) {
    int next = begin;
#if PLIANT_DEFORM_VECTOR_KERNEL
    feasible = SweptLanes4(in, begin, end, cost, touched, &next);
#endif
    feasible = feasible && SweptScalar(in, next, end, cost, touched);
    return feasible;
  });
  return feasible;
}

}  // namespace pliant::deform::internal
