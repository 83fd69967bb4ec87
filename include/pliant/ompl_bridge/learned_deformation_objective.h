// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Planning with learned sensitivities (Phillips-Grafflin 2017, ch. 4; research notes §2.2):
/// the Pareto-weighted swept-once objective of the ISRR 2015 planner, (1 − p)·length + p·C,
/// with the object sensitivities an ensemble of estimates (e.g. PIIRL's bootstrap replicas)
/// rather than the grid's, and a risk measure over the ensemble.
///
/// **Why it is cheap.** For a rigid body every charge of the swept-once cost (a body point in a
/// cell not yet deformed on the motion) costs exactly the cell's S (Eq. 3.1 with D_r = 0), so a
/// motion's deformation cost is C(S) = Σ_k S_k·n_k + c_0: n_k the charges in object k's cells
/// (deform::CountSweptObjects) and c_0 what the objects outside the ensemble cost at the grid's
/// sensitivities. The counts are computed once per motion, with the MotionSampler sub-states
/// and the kernels of WeightedDeformationObjective's kSweptOnce (charge_first_state = false);
/// each replica then costs a dot product. C is linear in S, so the cost under the ensemble mean
/// is the exact expectation over the replicas.
///
/// **Risk per motion, not per path.** OMPL adds motion costs along a path. The risk-aware modes
/// apply the risk measure to each motion, so a path's cost is Σ_e ρ(C_b(e)) and not ρ(Σ_e C_b(e)):
/// for the worst case Σ_e max_b C_b(e) >= max_b Σ_e C_b(e) (a sum of maxima is at least the
/// maximum of the sums), and for CVaR likewise (it is subadditive). Planners therefore minimise
/// an upper bound of the path's risk; it is tight when one replica is the worst on every motion
/// (e.g. only one object is uncertain), loose when different motions have different worst
/// replicas. The bound grows with subdivision, so a planner slightly favours paths of fewer,
/// longer motions, and its reported best cost is conservative: evaluate a final path's true
/// risk from the per-replica sums of ReplicaMotionCosts. (A quantile is not subadditive, so no
/// such bound holds for it; hence CVaR, not a quantile, is the third mode.)
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include <ompl/base/OptimizationObjective.h>
#include <Eigen/Core>

#include <pliant/deform/deformation_cost_model.h>
#include <pliant/ompl_bridge/motion_sampler.h>
#include <pliant/ompl_bridge/rigid_body_space.h>
#include <pliant/ompl_bridge/state_cost_model.h>

namespace pliant::model {
class RigidBodyCostModel;
}  // namespace pliant::model

namespace pliant::ompl_bridge {

namespace internal {
class MotionCostCache;  // internal/motion_cost_cache.h
}  // namespace internal

/// Sensitivities of K environment objects in B replicas (B = 1: a point estimate).
struct SensitivityEnsemble {
  /// The K objects, distinct; each must be an object id of material voxels of the environment.
  std::vector<std::uint32_t> object_ids;
  /// B × K: row b is replica b, column k the sensitivity of object_ids[k]; finite and >= 0, or +inf.
  Eigen::MatrixXd replicas;
};

/// The risk measure applied to a motion's costs over the replicas.
enum class SensitivityRisk {
  kMean,       ///< Cost at the ensemble mean: the exact expectation (C is linear in S).
  kWorstCase,  ///< Largest cost over the replicas.
  kCvar,       ///< Mean of the ⌈α·B⌉ largest replica costs (α = cvar_alpha); α = 1 is kMean.
};

/// Options of LearnedDeformationObjective.
struct LearnedDeformationObjectiveParams {
  double p = 0.5;                                 ///< Pareto weight in [0, 1].
  SensitivityRisk risk = SensitivityRisk::kMean;  ///< Risk measure over the replicas.
  double cvar_alpha = 0.1;                        ///< Tail fraction of kCvar, in (0, 1].
  double resolution = 0.0;                        ///< MotionSampler step (metres), 0 = grid resolution.
};

/// A motion's charges in the ensemble's objects (see the file comment).
struct LearnedMotionCharges {
  bool feasible = true;     ///< False if a sub-state is infeasible (rigid–rigid contact, bounds).
  Eigen::VectorXd counts;   ///< K: n_k, charges in object_ids[k]'s cells (zero when infeasible).
  double fixed_cost = 0.0;  ///< c_0: the deformation cost of the other objects at the grid's S.
};

/// (1 − p)·distance + p·ρ_b(C_b(s1, s2)) over a sensitivity ensemble, for one rigid body.
///
/// C_b is the swept-once deformation cost of the motion (as WeightedDeformationObjective with
/// kSweptOnce) in the environment whose ensemble objects have replica b's sensitivities
/// (deform::WithObjectSensitivities); ρ is the SensitivityRisk. A motion with an infeasible
/// sub-state, or whose cost is infinite in the risk's replicas (an S of +inf in an object it
/// deforms), costs infiniteCost(). stateCost(s) = p·ρ_b(c_b(s)), c_b the state's cost under
/// replica b, as WeightedDeformationObjective's p·c(s); motionCostHeuristic = (1 − p)·distance.
/// Feasibility does not depend on the ensemble's sensitivities; sensitivities of objects
/// outside the ensemble are the grid's (an S of +inf there is infeasible, as in the grid).
/// Immutable; const methods are thread safe; motion costs are memoised by state values.
class LearnedDeformationObjective final : public ompl::base::OptimizationObjective {
 public:
  /// @param cost a rigid body's model (model::RigidBodyCostModel) whose material points are all
  ///        rigid (D 0): only then is the cost linear in S.
  /// @throws std::invalid_argument for a null si, an incompatible space, another cost model, a
  ///         body with a deformable point, an empty ensemble, object ids that are repeated, not
  ///         material in the environment or not one per column, an entry that is NaN or
  ///         negative, p outside [0, 1], cvar_alpha outside (0, 1], or a bad resolution.
  LearnedDeformationObjective(const ompl::base::SpaceInformationPtr& si, StateCostModel cost,
                              SensitivityEnsemble ensemble, const LearnedDeformationObjectiveParams& params = {});
  /// A rigid body: StateCostModel(model, map).
  LearnedDeformationObjective(const ompl::base::SpaceInformationPtr& si,
                              std::shared_ptr<const deform::DeformationCostModel> model, const RigidBodyStateMap& map,
                              SensitivityEnsemble ensemble, const LearnedDeformationObjectiveParams& params = {});
  ~LearnedDeformationObjective() override;

  /// p·ρ_b(c_b(s)), or infiniteCost() if s is infeasible.
  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  /// (1 − p)·distance + p·ρ_b(C_b(s1, s2)) (see the class comment).
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// (1 − p)·distance, a lower bound of motionCost (C >= 0).
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// True only for p = 0.
  bool isSymmetric() const override;

  /// n_k and c_0 of the motion s1 → s2 (not memoised).
  LearnedMotionCharges Charges(const ompl::base::State* s1, const ompl::base::State* s2) const;
  /// B values: (1 − p)·distance + p·C_b(s1, s2) for each replica, all +inf if infeasible. Sum
  /// them along a path for the path's cost under each replica (not memoised).
  Eigen::VectorXd ReplicaMotionCosts(const ompl::base::State* s1, const ompl::base::State* s2) const;

  /// The ensemble.
  const SensitivityEnsemble& ensemble() const { return ensemble_; }
  /// The options.
  const LearnedDeformationObjectiveParams& params() const { return params_; }
  /// The sub-state generator.
  const MotionSampler& sampler() const { return sampler_; }

 private:
  // ρ over the replicas of the deformation cost with these charges.
  double Risk(const LearnedMotionCharges& charges) const;
  // Per-replica deformation costs C_b; +inf where an infinite S meets a count > 0.
  Eigen::VectorXd ReplicaDeformation(const LearnedMotionCharges& charges) const;
  // Charges of a sequence of body poses (charge_first_state as the motion or state needs).
  LearnedMotionCharges ChargesOf(const std::vector<Eigen::Isometry3d>& poses, bool charge_first_state) const;

  MotionSampler sampler_;
  SensitivityEnsemble ensemble_;
  LearnedDeformationObjectiveParams params_;
  const model::RigidBodyCostModel* rigid_;  // the sampler's model, as a rigid body
  // The body in the environment with every ensemble object at S 1: its swept-once cost is
  // Σ_k n_k + c_0, and its feasibility does not depend on the ensemble's sensitivities.
  std::shared_ptr<const deform::DeformationCostModel> counting_;
  Eigen::RowVectorXd mean_;  // K: the ensemble mean
  std::shared_ptr<internal::MotionCostCache> cache_;
};

}  // namespace pliant::ompl_bridge
