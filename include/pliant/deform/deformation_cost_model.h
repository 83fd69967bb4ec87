// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The cost of deformation of a rigidly moving point body in a voxel environment: state cost,
/// feasibility, per-point contacts, and the configuration-space cost gradient.
///
/// Phillips-Grafflin 2017 (WPI PhD thesis): state cost = Σ over body points of the pair cost of
/// Eq. 3.1 (§3.2.2); the C-space gradient of Eq. 3.2 maps each contact point's workspace SDF
/// gradient, weighted by its cost, through the point's rigid-body Jacobian (§3.2.4).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include <pliant/deform/internal/body_sphere_tree.h>
#include <pliant/deform/internal/clearance_field.h>
#include <pliant/deform/internal/state_cost_kernel.h>
#include <pliant/deform/out_of_bounds_policy.h>
#include <pliant/deform/pair_cost.h>
#include <pliant/deform/point_body.h>
#include <pliant/grid/signed_distance_field.h>

namespace pliant::deform {

/// Options of DeformationCostModel.
struct DeformationCostModelParams {
  /// Meaning of body points outside the environment grid.
  OutOfBoundsPolicy out_of_bounds = OutOfBoundsPolicy::kInfeasible;
  /// How the environment's signed distance field is built.
  grid::SdfParams sdf;
  /// Weight of a rigid–rigid (infeasible) contact point in the gradient surrogate; feasible
  /// contact points are weighted by their pair cost.
  double infeasible_point_weight = 1.0;
};

/// Result of evaluating one state.
///
/// EvaluateState stops as soon as the state is known to be infeasible (the cost no longer
/// matters), so for an infeasible state the two counts cover only the points examined up to
/// that block: num_infeasible_points >= 1 there, exact counts come from ComputeContacts().
/// For a feasible state both counts are exact.
struct StateCost {
  /// False if any point pair is rigid–rigid, any cost is infinite, the pose is not finite, or
  /// (with OutOfBoundsPolicy::kInfeasible) any point is outside the grid.
  bool feasible = true;
  /// Σ of pair costs (Eq. 3.1) over the points; 0 when infeasible.
  double cost = 0.0;
  /// Points whose pair is infeasible (a lower bound when infeasible, see above).
  int num_infeasible_points = 0;
  /// Points outside the environment grid (a lower bound when infeasible).
  int num_out_of_bounds_points = 0;
};

/// One body point that pays for deformation, is infeasible, or lies outside the grid.
struct PointContact {
  int point_index = 0;                                    ///< Index into the PointBody.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();           ///< Point in the world.
  bool out_of_bounds = false;                             ///< Outside the environment grid.
  grid::GridIndex voxel = grid::GridIndex::Constant(-1);  ///< Environment cell (−1s if outside).
  std::uint32_t object_id = 0;                            ///< Environment object id (0 if outside).
  std::optional<double> cost;                             ///< Pair cost; nullopt = infeasible.
  double penetration = 0.0;          ///< max(0, −SDF) at the point, metres.
  Eigen::Vector3d sdf_gradient_W = Eigen::Vector3d::Zero();  ///< SDF gradient (points outward).
};

/// Gradient with respect to a world-frame twist of the body: rows 0–2 translation (∂/∂t),
/// rows 3–5 rotation about the body origin (∂/∂ω, X(ω) = exp([ω]×)·R_WB, origin fixed).
using SpatialGradient = Eigen::Matrix<double, 6, 1>;

/// SE(2) part (x, y, yaw about world z) of a spatial gradient.
inline Eigen::Vector3d ToSE2Gradient(const SpatialGradient& g) { return Eigen::Vector3d(g[0], g[1], g[5]); }


/// Cost model over an immutable environment grid and body (the Pinocchio model/data split:
/// queries allocate nothing shared, so every const method is safe from many threads).
///
/// Invariants: the environment's voxels are valid (checked at construction); the SDF is built
/// once from the cells that are material (DeformationVoxel::is_material()).
class DeformationCostModel final {
 public:
  /// @throws std::invalid_argument for null inputs, invalid environment voxels (naming the
  ///         cell) or parameters.
  DeformationCostModel(std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> environment,
                       std::shared_ptr<const PointBody> body, const DeformationCostModelParams& params = {});

  /// A model of another body in the same environment, sharing this model's grid, SDF and
  /// parameters (nothing is rebuilt): one model per link of an articulated body.
  /// @throws std::invalid_argument if `body` is null.
  DeformationCostModel WithBody(std::shared_ptr<const PointBody> body) const;

  /// State cost at body pose X_WB (the hot path: one transform and one gather per point; the
  /// loops are compiled in the library, see internal/state_cost_kernel.h).
  StateCost EvaluateState(const Eigen::Isometry3d& X_WB) const;
  /// EvaluateState(X_WB).feasible.
  bool IsFeasible(const Eigen::Isometry3d& X_WB) const { return EvaluateState(X_WB).feasible; }

  /// Points that pay (cost > 0), are infeasible, or are outside the grid (unless the policy
  /// is kFree), with penetration and SDF gradient.
  std::vector<PointContact> ComputeContacts(const Eigen::Isometry3d& X_WB) const;

  /// The smooth surrogate whose gradient is Eq. 3.2: E(q) = Σ_i w_i · (−SDF(x_i(q))) over the
  /// contacts at `X_weights` (weights w_i = pair cost, or infeasible_point_weight), evaluated at
  /// X_WB. With X_weights = X_WB this is the penetration energy of the current contacts.
  double PenetrationEnergy(const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_weights) const;

  /// ∂E/∂(t, ω) at X_WB (contacts and weights frozen at X_WB): Σ_i J_i^T g_i with
  /// g_i = −w_i ∇SDF(x_i) and J_i = [I | −[R p_i]×]. Descend along −gradient to push the body
  /// out of material. Zero if there are no contacts.
  SpatialGradient ComputeCostGradient(const Eigen::Isometry3d& X_WB) const;

  /// Smallest SDF value over the body's material points, metres (negative = penetration).
  double Clearance(const Eigen::Isometry3d& X_WB) const;

  /// Calls visit(point_index, in_bounds, linear_cell) for every body point at X_WB, with the
  /// exact cell arithmetic of EvaluateState. linear_cell is meaningful only when in_bounds.
  template <typename Visit>
  void VisitPointCells(const Eigen::Isometry3d& X_WB, Visit&& visit) const;

  /// Environment grid.
  const grid::VoxelGrid<DeformationVoxel>& environment() const { return *environment_; }
  /// Body.
  const PointBody& body() const { return *body_; }
  /// Signed distance field of the environment's material.
  const grid::SignedDistanceField& sdf() const { return *sdf_; }
  /// Shared pointer to it (for layers that keep the field, e.g. the simulator's normals).
  const std::shared_ptr<const grid::SignedDistanceField>& sdf_ptr() const { return sdf_; }
  /// Parameters.
  const DeformationCostModelParams& params() const { return params_; }
  /// Material assumed outside the grid under the current policy (Empty for kFree and
  /// kInfeasible, DeformationVoxel::Rigid(1) for kRigid).
  DeformationVoxel out_of_bounds_voxel() const {
    return params_.out_of_bounds == OutOfBoundsPolicy::kRigid ? DeformationVoxel::Rigid(1.0f)
                                                              : DeformationVoxel::Empty();
  }

 private:
  std::shared_ptr<const grid::VoxelGrid<DeformationVoxel>> environment_;
  std::shared_ptr<const PointBody> body_;
  DeformationCostModelParams params_;
  std::shared_ptr<const grid::SignedDistanceField> sdf_;  // shared by WithBody copies
  std::shared_ptr<const internal::BodySphereTree> body_tree_;  // EvaluateState's broad phase
  std::shared_ptr<const std::vector<std::uint8_t>> clearance_;  // broad phase; shared by WithBody copies

  friend StateCost internal::EvaluateStateKernel(const DeformationCostModel&, const Eigen::Isometry3d&,
                                                internal::StateKernelPath);
  friend bool internal::SweptStateKernel(const DeformationCostModel&, const Eigen::Isometry3d&,
                                         const internal::RemovedCells&, double*,
                                         std::vector<std::int64_t>*);
};

}  // namespace pliant::deform

#include <pliant/deform/deformation_cost_model-inl.h>
