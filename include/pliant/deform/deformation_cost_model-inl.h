// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_cost_model.h. Do not include directly.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <type_traits>

namespace pliant::deform {
namespace internal {

#if defined(__GNUC__)  // GCC and Clang: 4-lane vectors (SSE2 on x86-64, NEON on AArch64)
#define PLIANT_DEFORM_VECTOR_KERNEL 1
/// Four floats, one body point per lane, for EvaluateState's SIMD loop.
typedef float Float4 __attribute__((vector_size(16)));
/// Four int32 lanes (cell indices, lane masks).
typedef std::int32_t Int4 __attribute__((vector_size(16)));
#else
#define PLIANT_DEFORM_VECTOR_KERNEL 0
#endif
/// Truncating float → int32 (static_cast semantics), per lane for vector types; by pointer so
/// no function returns an AVX vector by value.
template <typename I, typename F>
__attribute__((always_inline)) inline void ConvertToInt(const F& v, I* out) {
  if constexpr (std::is_same_v<F, float>) {
    *out = static_cast<I>(v);
  } else {
    *out = __builtin_convertvector(v, I);
  }
}

/// Body-to-cell-coordinates map of one pose, in floats: u = A·p_B + b is the point in grid
/// cell units (cell (i,j,k) covers [i, i+1) …). Shared by every per-point loop so all of them
/// agree on which cell a point is in.
struct CellTransform {
  float a[9];
  float b[3];
  float n[3];   // dims as floats
  float top[3]; // largest valid cell coordinate, dims − 1
  std::int32_t nx, nxy;

  CellTransform(const grid::GridGeometry& g, const Eigen::Isometry3d& X_WB) {
    const Eigen::Isometry3d X_GB = g.X_GW() * X_WB;
    const double inv = 1.0 / g.resolution();
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a[3 * r + c] = static_cast<float>(X_GB.linear()(r, c) * inv);
      b[r] = static_cast<float>(X_GB.translation()[r] * inv);
      n[r] = static_cast<float>(g.dims()[r]);
      top[r] = static_cast<float>(g.dims()[r] - 1);
    }
    nx = g.dims().x();
    nxy = g.dims().x() * g.dims().y();
  }

  /// The arithmetic of Cell, written once for F = float (I = int32; *inside is 1 or 0) and for
  /// GCC/Clang vectors (I the int vector; *inside is −1 in the lanes inside, else 0), so the
  /// scalar and SIMD loops compute bit-identical cells. Clamped with std::min's rule
  /// (NaN-safe) before the float→int conversion, so `linear` is always a valid index.
  template <typename F, typename I>
  __attribute__((always_inline)) void CellOf(const F& x, const F& y, const F& z, I* linear, I* inside) const {
    const F ux = a[0] * x + a[1] * y + a[2] * z + b[0];
    const F uy = a[3] * x + a[4] * y + a[5] * z + b[1];
    const F uz = a[6] * x + a[7] * y + a[8] * z + b[2];
    *inside = (ux >= 0.0f) & (ux < n[0]) & (uy >= 0.0f) & (uy < n[1]) & (uz >= 0.0f) & (uz < n[2]);
    const F px = ux > 0.0f ? ux : F{}, py = uy > 0.0f ? uy : F{}, pz = uz > 0.0f ? uz : F{};
    const F tx = F{} + top[0], ty = F{} + top[1], tz = F{} + top[2];
    const F cx = tx < px ? tx : px, cy = ty < py ? ty : py, cz = tz < pz ? tz : pz;
    I ix, iy, iz;
    ConvertToInt(cx, &ix);
    ConvertToInt(cy, &iy);
    ConvertToInt(cz, &iz);
    *linear = ix + nx * iy + nxy * iz;
  }

  /// Cell of body point (x, y, z); returns false if outside.
  bool Cell(float x, float y, float z, std::int32_t* linear) const {
    std::int32_t inside;
    CellOf(x, y, z, linear, &inside);
    return inside != 0;
  }
};

}  // namespace internal
}  // namespace pliant::deform

#include <pliant/deform/internal/state_cost_kernel.h>

namespace pliant::deform {
namespace internal {

inline grid::SignedDistanceField ValidateAndBuildSdf(const grid::VoxelGrid<DeformationVoxel>* environment,
                                                     const PointBody* body, const DeformationCostModelParams& params) {
  PLIANT_THROW_UNLESS(environment != nullptr, "DeformationCostModel: environment grid is null");
  PLIANT_THROW_UNLESS(body != nullptr, "DeformationCostModel: body is null");
  PLIANT_THROW_UNLESS(std::isfinite(params.infeasible_point_weight) && params.infeasible_point_weight >= 0.0,
                      "DeformationCostModel: infeasible_point_weight must be finite and >= 0, got "
                          << params.infeasible_point_weight);
  const grid::GridGeometry& g = environment->geometry();
  for (std::int64_t i = 0; i < g.num_cells(); ++i) {
    const DeformationVoxel& v = (*environment)[i];
    if (v == DeformationVoxel::Empty()) continue;
    const grid::GridIndex c = g.IndexOf(i);
    ValidateDeformationVoxel(v, "DeformationCostModel: environment cell (" + std::to_string(c.x()) + ", " +
                                    std::to_string(c.y()) + ", " + std::to_string(c.z()) + ")");
  }
  return grid::BuildSignedDistanceField(*environment, [](const DeformationVoxel& v) { return v.is_material(); },
                                        params.sdf);
}

}  // namespace internal

inline DeformationCostModel::DeformationCostModel(std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> environment,
                                                  std::shared_ptr<const PointBody> body,
                                                  const DeformationCostModelParams& params)
    : environment_(std::move(environment)),
      body_(std::move(body)),
      params_(params),
      sdf_(std::make_shared<const grid::SignedDistanceField>(
          internal::ValidateAndBuildSdf(environment_.get(), body_.get(), params))),
      body_tree_(std::make_shared<const internal::BodySphereTree>(internal::BuildBodySphereTree(*body_))),
      clearance_(std::make_shared<const std::vector<std::uint8_t>>(internal::BuildClearanceField(*sdf_))) {}

inline DeformationCostModel DeformationCostModel::WithBody(std::shared_ptr<const PointBody> body) const {
  PLIANT_THROW_UNLESS(body != nullptr, "DeformationCostModel::WithBody: body is null");
  DeformationCostModel copy = *this;
  copy.body_ = std::move(body);
  copy.body_tree_ = std::make_shared<const internal::BodySphereTree>(internal::BuildBodySphereTree(*copy.body_));
  return copy;
}

namespace internal {

/// Runs the narrow phase (SIMD lanes, then the scalar tail) over points [begin, end) of the
/// sphere tree's arrays; returns false if the state is already infeasible.
inline bool EvaluatePointRun(const StateKernelInput& all, int begin, int end, bool allow_avx2,
                             StateKernelSums* total) {
  StateKernelInput in = all;
  in.x += begin, in.y += begin, in.z += begin, in.d += begin, in.s += begin;
  in.n = end - begin;
  StateKernelSums sums;
#if PLIANT_DEFORM_AVX2_KERNEL
  if (allow_avx2 && CpuHasAvx2())
    StateKernelAvx2(in, &sums);
  else
#endif
#if PLIANT_DEFORM_VECTOR_KERNEL
    VectorStateKernel<Float4, Int4>(in, ScalarGather{}, &sums);
#endif
  (void)allow_avx2;
  ScalarStateKernel(in, &sums);  // the last n mod lanes points (all of them without SIMD)
  total->sum += sums.sum;
  total->infeasible += sums.infeasible;
  total->outside += sums.outside;
  return sums.infeasible == 0 && !(in.outside_is_fatal && sums.outside > 0);
}

/// EvaluateState's body; `allow_avx2 = false` forces the 4-lane kernel (benchmarks compare
/// both paths against the same baseline).
///
/// Broad phase: a node of the body's sphere tree (centre c, radius r) is skipped when its
/// sphere lies inside the grid and the distance field at the cell holding c (read from the
/// byte-per-cell clearance field, rounded down to half cells, so never larger than the SDF) exceeds
/// r + √3·res: every point of the node is within r of c, a point's cell centre within
/// (√3/2)·res of the point, and c's cell centre within (√3/2)·res of c, so no point can share
/// a cell with material (non-material cells cost 0 and are feasible, Eq. 3.1). Skipping is
/// therefore exact; only the summation order of the remaining points changes.
inline StateCost EvaluateStateKernel(const DeformationCostModel& model, const Eigen::Isometry3d& X_WB,
                                     bool allow_avx2) {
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
    if (run_end > run_begin) feasible = EvaluatePointRun(in, run_begin, run_end, allow_avx2, &sums);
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

}  // namespace internal

inline StateCost DeformationCostModel::EvaluateState(const Eigen::Isometry3d& X_WB) const {
  return internal::EvaluateStateKernel(*this, X_WB, /*allow_avx2=*/true);
}

template <typename Visit>
void DeformationCostModel::VisitPointCells(const Eigen::Isometry3d& X_WB, Visit&& visit) const {
  const internal::CellTransform cells(environment_->geometry(), X_WB);
  for (int i = 0; i < body_->size(); ++i) {
    std::int32_t linear;
    const bool in = cells.Cell(body_->x()[i], body_->y()[i], body_->z()[i], &linear);
    visit(i, in, static_cast<std::int64_t>(linear));
  }
}

inline std::vector<PointContact> DeformationCostModel::ComputeContacts(const Eigen::Isometry3d& X_WB) const {
  std::vector<PointContact> contacts;
  if (!X_WB.matrix().allFinite()) return contacts;
  const grid::GridGeometry& g = environment_->geometry();
  VisitPointCells(X_WB, [&](int i, bool in, std::int64_t linear) {
    if (!in && params_.out_of_bounds == OutOfBoundsPolicy::kFree) return;
    const DeformationVoxel e = in ? (*environment_)[linear] : out_of_bounds_voxel();
    const std::optional<double> cost = PairCost(e, body_->material(i));
    if (in && cost && *cost == 0.0) return;
    PointContact contact;
    contact.point_index = i;
    contact.p_W = X_WB * body_->point(i);
    contact.out_of_bounds = !in;
    if (in) {
      contact.voxel = g.IndexOf(linear);
      contact.object_id = e.object_id;
    }
    contact.cost = cost;
    if (!in && params_.out_of_bounds == OutOfBoundsPolicy::kInfeasible) contact.cost = std::nullopt;
    double value;
    sdf_->ValueAndGradient(contact.p_W, &value, &contact.sdf_gradient_W);
    contact.penetration = std::max(0.0, -value);
    contacts.push_back(contact);
  });
  return contacts;
}

inline double DeformationCostModel::PenetrationEnergy(const Eigen::Isometry3d& X_WB,
                                                      const Eigen::Isometry3d& X_weights) const {
  double energy = 0.0;
  for (const PointContact& c : ComputeContacts(X_weights)) {
    const double w = c.cost ? *c.cost : params_.infeasible_point_weight;
    energy -= w * sdf_->Value(X_WB * body_->point(c.point_index));
  }
  return energy;
}

inline SpatialGradient DeformationCostModel::ComputeCostGradient(const Eigen::Isometry3d& X_WB) const {
  SpatialGradient gradient = SpatialGradient::Zero();
  for (const PointContact& c : ComputeContacts(X_WB)) {
    const double w = c.cost ? *c.cost : params_.infeasible_point_weight;
    const Eigen::Vector3d g_i = -w * c.sdf_gradient_W;           // ∂E/∂x_i
    const Eigen::Vector3d r_i = c.p_W - X_WB.translation();      // R_WB · p_B
    gradient.head<3>() += g_i;
    gradient.tail<3>() += r_i.cross(g_i);
  }
  return gradient;
}

inline double DeformationCostModel::Clearance(const Eigen::Isometry3d& X_WB) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < body_->size(); ++i) {
    if (!body_->material(i).is_material()) continue;
    clearance = std::min(clearance, sdf_->Value(X_WB * body_->point(i)));
  }
  return clearance;
}

}  // namespace pliant::deform

