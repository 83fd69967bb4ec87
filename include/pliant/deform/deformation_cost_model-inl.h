// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Implementation of deformation_cost_model.h. Do not include directly.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

namespace pliant::deform {
namespace internal {

#if defined(__GNUC__)  // GCC and Clang: 4-lane vectors (SSE2 on x86-64, NEON on AArch64)
#define PLIANT_DEFORM_VECTOR_KERNEL 1
/// Four floats, one body point per lane, for EvaluateState's SIMD loop.
typedef float Float4 __attribute__((vector_size(16)));
/// Four int32 lanes (cell indices, lane masks).
typedef std::int32_t Int4 __attribute__((vector_size(16)));
/// Truncating float → int32, per lane (static_cast semantics).
inline Int4 ToInt32(Float4 v) { return __builtin_convertvector(v, Int4); }
#else
#define PLIANT_DEFORM_VECTOR_KERNEL 0
#endif
/// Truncating float → int32.
inline std::int32_t ToInt32(float v) { return static_cast<std::int32_t>(v); }
/// std::min's rule, (b < a) ? b : a, by value so it also works per lane.
template <typename F>
inline F MinOf(F a, F b) {
  return b < a ? b : a;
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

  /// The arithmetic of Cell, written once for F = float (returns nonzero if inside) and for
  /// F = Float4 (I = Int4; returns −1 in the lanes inside, else 0), so the scalar and SIMD
  /// loops compute bit-identical cells.
  template <typename F, typename I>
  auto CellOf(F x, F y, F z, I* linear) const {
    const F ux = a[0] * x + a[1] * y + a[2] * z + b[0];
    const F uy = a[3] * x + a[4] * y + a[5] * z + b[1];
    const F uz = a[6] * x + a[7] * y + a[8] * z + b[2];
    const auto in = (ux >= 0.0f) & (ux < n[0]) & (uy >= 0.0f) & (uy < n[1]) & (uz >= 0.0f) & (uz < n[2]);
    const F cx = MinOf(ux > 0.0f ? ux : F{}, F{} + top[0]);
    const F cy = MinOf(uy > 0.0f ? uy : F{}, F{} + top[1]);
    const F cz = MinOf(uz > 0.0f ? uz : F{}, F{} + top[2]);
    *linear = ToInt32(cx) + nx * ToInt32(cy) + nxy * ToInt32(cz);
    return in;
  }

  /// Cell of body point (x, y, z); returns false if outside. Branch-free: the coordinates are
  /// clamped (NaN-safe) before the float→int conversion, so `linear` is always a valid index.
  bool Cell(float x, float y, float z, std::int32_t* linear) const { return CellOf(x, y, z, linear) != 0; }
};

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
      sdf_(internal::ValidateAndBuildSdf(environment_.get(), body_.get(), params)) {}

inline StateCost DeformationCostModel::EvaluateState(const Eigen::Isometry3d& X_WB) const {
  StateCost result;
  if (!X_WB.matrix().allFinite()) {
    result.feasible = false;
    return result;
  }
  const internal::CellTransform cells(environment_->geometry(), X_WB);
  const DeformationVoxel outside = out_of_bounds_voxel();
  const DeformationVoxel* env = environment_->data();
  const float* px = body_->x();
  const float* py = body_->y();
  const float* pz = body_->z();
  const float* pd = body_->deformability();
  const float* ps = body_->sensitivity();
  const int n = body_->size();
  double sum = 0.0;
  int infeasible = 0, outside_count = 0;
  int i = 0;
#if PLIANT_DEFORM_VECTOR_KERNEL
  // Four points per step through the same CellOf and PairCostKernel as the scalar loop below
  // (which finishes the last n mod 4 points). The costs are added one by one in point order,
  // so the result is bit-identical to the scalar loop's. Branch-free: ~2× the scalar loop,
  // whose data-dependent branches mispredict at material boundaries.
  using internal::Float4;
  using internal::Int4;
  Int4 infeasible4 = {}, outside4 = {};
  for (; i + 4 <= n; i += 4) {
    Float4 x, y, z, d, s;
    std::memcpy(&x, px + i, sizeof x);
    std::memcpy(&y, py + i, sizeof y);
    std::memcpy(&z, pz + i, sizeof z);
    std::memcpy(&d, pd + i, sizeof d);
    std::memcpy(&s, ps + i, sizeof s);
    Int4 linear;
    const Int4 in = cells.CellOf(x, y, z, &linear);
    const Float4 de_in = {env[linear[0]].deformability, env[linear[1]].deformability, env[linear[2]].deformability,
                          env[linear[3]].deformability};
    const Float4 se_in = {env[linear[0]].sensitivity, env[linear[1]].sensitivity, env[linear[2]].sensitivity,
                          env[linear[3]].sensitivity};
    const Float4 de = in ? de_in : Float4{} + outside.deformability;
    const Float4 se = in ? se_in : Float4{} + outside.sensitivity;
    Float4 c;
    infeasible4 -= internal::PairCostKernel(de, se, d, s, &c);  // −1 per infeasible lane
    outside4 -= in == 0;
    sum += c[0];
    sum += c[1];
    sum += c[2];
    sum += c[3];
  }
  infeasible = infeasible4[0] + infeasible4[1] + infeasible4[2] + infeasible4[3];
  outside_count = outside4[0] + outside4[1] + outside4[2] + outside4[3];
#endif
  for (; i < n; ++i) {
    std::int32_t linear;
    const bool in = cells.Cell(px[i], py[i], pz[i], &linear);
    const DeformationVoxel& e = env[linear];
    const float de = in ? e.deformability : outside.deformability;
    const float se = in ? e.sensitivity : outside.sensitivity;
    float c;
    infeasible += internal::PairCostKernel(de, se, pd[i], ps[i], &c);
    sum += c;
    outside_count += in ? 0 : 1;
  }
  result.num_infeasible_points = infeasible;
  result.num_out_of_bounds_points = outside_count;
  result.feasible = infeasible == 0 && !(params_.out_of_bounds == OutOfBoundsPolicy::kInfeasible && outside_count > 0);
  result.cost = result.feasible ? sum : 0.0;
  return result;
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
    sdf_.ValueAndGradient(contact.p_W, &value, &contact.sdf_gradient_W);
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
    energy -= w * sdf_.Value(X_WB * body_->point(c.point_index));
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
    clearance = std::min(clearance, sdf_.Value(X_WB * body_->point(i)));
  }
  return clearance;
}

}  // namespace pliant::deform
